#pragma once
// Where a robot stands at the workbench, and tool-down IK in workbench coordinates.
//
// Workbench frame (paper §3, path.h): origin at the bench centre, x right, y up (away from the
// robot), z up, the bench surface at z = 0. Camera poses (x_m, y_m, yaw_rad) follow
// camera_config.h: yaw is the heading of image-up.
//
// The default placements (numbers and the reasoning in placement.cc):
//   irb4600: base 1.40 m in front of the centre (−y), foot 0.70 m below the bench, facing +y;
//            reaches the whole 1.0 × 0.84 m area at every yaw with > 25° joint margins.
//   kr6r900: base 0.47 m in front of the centre, foot 0.20 m below the bench, facing +y;
//            901.5 mm of reach cannot cover 1.0 × 0.84 m from outside it: verified area is the
//            full 1.0 m width by 0.44 m (|y| ≤ 0.22).

#include <string>

#include <Eigen/Geometry>

#include "sim_publisher/robot/kinematics.h"
#include "sim_publisher/robot/robot_model.h"

namespace vpf::sim {

struct RobotPlacement {
  Eigen::Isometry3d base_in_workbench = Eigen::Isometry3d::Identity();
  double tool_height_m = 0.20;  // TCP (camera centre) above the bench surface
  // Tool down over the bench centre at yaw = π/2 (image-up = +y, the paper-style fixed
  // orientation), A4 = A6 = 0: the camera can then wind ≈ ±1 turn either way before A6 runs
  // out (IRB 4600 ±400°, KR6 ±350°); beyond that solve_ik stops converging.
  JointVector home_q = JointVector::Zero();
  // Centred area |x| ≤ x(), |y| ≤ y() in which every point is reachable tool-down at every yaw
  // (checked by tests/unit/robot_placement_test.cc on a grid of points and yaws).
  Eigen::Vector2d reachable_half_extent_m = Eigen::Vector2d::Zero();
};

// Throws std::runtime_error for a name other than those of known_robot_names().
RobotPlacement default_placement(const std::string& robot_name);

// The tool-down TCP pose over workbench point (x_m, y_m) at the placement's tool height,
// expressed in the robot BASE frame (what solve_ik wants).
Eigen::Isometry3d tool_down_target(const RobotPlacement& placement, double x_m, double y_m, double yaw_rad);

// TCP pose in the workbench frame at q.
Eigen::Isometry3d tcp_in_workbench(const RobotModel& model, const RobotPlacement& placement, const JointVector& q);

// A starting configuration for a tool-down target far from the current one (a reset, a jump):
// home_q with axis 1 turned towards the point and axis 6 turned to the yaw, so the arm keeps
// home's elbow-up, wrist-down branch and solve_ik only has to stretch or fold it.
JointVector ik_seed_for(const RobotModel& model, const RobotPlacement& placement, double x_m, double y_m,
                        double yaw_rad);

// Tool-down IK over a workbench point, seeded with q_seed (the previous step's q).
IkResult solve_tool_down(const RobotModel& model, const RobotPlacement& placement, double x_m, double y_m,
                         double yaw_rad, const JointVector& q_seed, const IkOptions& options = {});

// Whether (x_m, y_m, yaw_rad) is reachable tool-down within the joint limits: solve_tool_down
// from q_seed, and if that fails, from ik_seed_for().
bool reachable(const RobotModel& model, const RobotPlacement& placement, double x_m, double y_m, double yaw_rad,
               const JointVector& q_seed);

}  // namespace vpf::sim
