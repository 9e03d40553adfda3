#include "sim_publisher/robot/placement.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vpf::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// Both robots stand in front of the bench (−y side) and face +y, upright.
Eigen::Isometry3d base_facing_plus_y(double distance_m, double foot_below_bench_m) {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  base.translation() = Eigen::Vector3d(0.0, -distance_m, -foot_below_bench_m);
  return base;
}

}  // namespace

RobotPlacement default_placement(const std::string& robot_name) {
  RobotPlacement p;
  // Camera 0.20 m above the bench: with a 27° field of view that is the 96 mm footprint of
  // camera_config.h, and the 0.10 m tool keeps the wrist 0.3–0.4 m above the surface.
  p.tool_height_m = 0.20;
  if (robot_name == "irb4600") {
    // On the floor, the bench surface 0.70 m above the foot, the bench centre 1.40 m ahead.
    // The wrist centre then stays 1.0–1.85 m from A2 (links 1.095 m and 1.282 m): away from
    // both the stretched and the folded elbow, and the shoulder singularity (A1 axis) is
    // 0.98 m from the nearest bench point. Grid check (21 × 17 points × 24 yaws) over the
    // full 1.0 × 0.84 m area: all reachable; A1 ±27°, A2 −23…+26°, A3 −2…+47°,
    // A5 61…67° (limits ±180, −90…150, −180…75, −125…120): margins > 25°.
    p.base_in_workbench = base_facing_plus_y(1.40, 0.70);
    p.home_q << 0.0, 0.0240561954, 0.4754345965, 0.0, 1.0713055349, 0.0;
    p.reachable_half_extent_m = Eigen::Vector2d(0.50, 0.42);
    return p;
  }
  if (robot_name == "kr6r900") {
    // 901.5 mm reach from A1 (876.5 mm from A2 to the wrist centre): a far corner of the
    // 1.0 × 0.84 m area is ≥ 0.98 m from any point outside the area, so the full area is out
    // of reach for a robot standing beside it (a robot inside or above it would pass through
    // its own shoulder singularity mid-bench). Kept: the full 1.0 m width in x (the paper's
    // real run spans 935 mm in x), the largest y range with ≥ 0.25 m between the A1 axis and
    // the nearest bench point (clearance for the column and the wrist). Searched: foot
    // 0–0.35 m below the bench, 0.42–0.55 m from the centre. Chosen: 0.47 m, foot 0.20 m
    // below (wrist centre 0.18 m above A2): mounted higher, points near the robot fold A3
    // onto its limit and straighten A5 into the wrist singularity; lower loses far reach.
    // Reachable at every yaw: |x| ≤ 0.50, |y| ≤ 0.25 (grid check); declared |y| ≤ 0.22, which
    // keeps ≥ 9° joint margins and the smallest Jacobian singular value ≥ 0.09 there.
    // Same-aspect alternative at this placement: 0.74 × (1.0 × 0.84) = 0.74 × 0.62 m reaches
    // (0.76 does not), but with < 1° to the A3 limit near the robot.
    p.base_in_workbench = base_facing_plus_y(0.47, 0.20);
    p.home_q << 0.0, -1.3181478762, 2.0677744164, 0.0, 0.8211697866, 0.0;
    p.reachable_half_extent_m = Eigen::Vector2d(0.50, 0.22);
    return p;
  }
  throw std::runtime_error("no default placement for robot '" + robot_name + "'; valid names: irb4600, kr6r900");
}

Eigen::Isometry3d tool_down_target(const RobotPlacement& placement, double x_m, double y_m, double yaw_rad) {
  return placement.base_in_workbench.inverse() * tool_down_pose(x_m, y_m, placement.tool_height_m, yaw_rad);
}

Eigen::Isometry3d tcp_in_workbench(const RobotModel& model, const RobotPlacement& placement, const JointVector& q) {
  return placement.base_in_workbench * forward_kinematics(model, q);
}

JointVector ik_seed_for(const RobotModel& model, const RobotPlacement& placement, double x_m, double y_m,
                        double yaw_rad) {
  const Eigen::Isometry3d target = tool_down_target(placement, x_m, y_m, yaw_rad);
  JointVector q = placement.home_q;
  ChainFrames frames;
  compute_chain_frames(model, q, frames);
  // Axis 1 turns the whole arm about the (vertical) base axis: aim it at the target.
  const Eigen::Vector3d home_p = frames.tcp.translation();
  const Eigen::Vector3d target_p = target.translation();
  const double turn_rad =
      std::remainder(std::atan2(target_p.y(), target_p.x()) - std::atan2(home_p.y(), home_p.x()), 2 * kPi);
  const double axis1_up = (frames.joint[0].linear() * model.joints[0].axis).z();  // ±1
  q[0] += axis1_up * turn_rad;
  // Axis 6 (vertical while the tool points down) sets the remaining yaw.
  compute_chain_frames(model, q, frames);
  const double yaw_left_rad = std::remainder(tool_yaw_rad(target) - tool_yaw_rad(frames.tcp), 2 * kPi);
  const double axis6_up = (frames.joint[5].linear() * model.joints[5].axis).z();
  q[5] += axis6_up * yaw_left_rad;
  const RobotJoint& j6 = model.joints[5];
  if (q[5] > j6.upper_rad) q[5] -= 2 * kPi;
  if (q[5] < j6.lower_rad) q[5] += 2 * kPi;
  return clamp_to_limits(model, q);
}

IkResult solve_tool_down(const RobotModel& model, const RobotPlacement& placement, double x_m, double y_m,
                         double yaw_rad, const JointVector& q_seed, const IkOptions& options) {
  return solve_ik(model, tool_down_target(placement, x_m, y_m, yaw_rad), q_seed, options);
}

bool reachable(const RobotModel& model, const RobotPlacement& placement, double x_m, double y_m, double yaw_rad,
               const JointVector& q_seed) {
  if (solve_tool_down(model, placement, x_m, y_m, yaw_rad, q_seed).converged) return true;
  const JointVector seed = ik_seed_for(model, placement, x_m, y_m, yaw_rad);
  return solve_tool_down(model, placement, x_m, y_m, yaw_rad, seed).converged;
}

}  // namespace vpf::sim
