#pragma once
// Kinematics of a RobotModel: forward kinematics, the geometric Jacobian, a damped
// least-squares IK that is warm-started every control step, and the tool-down camera pose.
// Everything is in the robot BASE frame unless a name says otherwise; q in rad.
// Every function requires model.joints.size() == kRobotDof (load_robot_model guarantees it).

#include <array>

#include <Eigen/Geometry>

#include "sim_publisher/robot/robot_model.h"

namespace vpf::sim {

using Jacobian6 = Eigen::Matrix<double, 6, kRobotDof>;

// World (base) frames of every joint and of the TCP at one q.
struct ChainFrames {
  std::array<Eigen::Isometry3d, kRobotDof> joint;  // joint i's frame (its axis passes through it)
  Eigen::Isometry3d tcp;
};

void compute_chain_frames(const RobotModel& model, const JointVector& q, ChainFrames& out);

// Base → TCP.
Eigen::Isometry3d forward_kinematics(const RobotModel& model, const JointVector& q);

// Rows 0–2: TCP linear velocity, rows 3–5: angular velocity, both in the base frame, per unit
// joint velocity: column i = [z_i × (p_tcp − p_i); z_i].
Jacobian6 geometric_jacobian(const RobotModel& model, const JointVector& q);
Jacobian6 geometric_jacobian(const ChainFrames& frames, const RobotModel& model);

struct IkOptions {
  int max_iterations = 100;  // each tried step counts, accepted or not
  double position_tolerance_m = 1e-5;
  double orientation_tolerance_rad = 1e-4;
  double damping = 1e-3;  // initial Levenberg–Marquardt λ (m or rad)
  // Largest change of any joint per iteration: keeps far-away solves on the seed's branch
  // (elbow, wrist) instead of leaping to another configuration.
  double max_step_rad = 0.25;
};

struct IkResult {
  JointVector q = JointVector::Zero();  // always within the joint limits
  bool converged = false;
  double position_error_m = 0.0;
  double orientation_error_rad = 0.0;
  int iterations = 0;
};

// Levenberg–Marquardt on the 6-D pose error [p_target − p; log(R_target·Rᵀ)], starting from
// q_seed clamped to the limits; steps that would leave a limit are re-solved without that joint.
// The error is a rotation-matrix log, so yaw wrap-around (±π) needs no special handling and the
// result stays continuous with the seed. About 2–4 iterations when seeded with the previous
// control step's solution.
IkResult solve_ik(const RobotModel& model, const Eigen::Isometry3d& target, const JointVector& q_seed,
                  const IkOptions& options = {});

// The TCP pose at (x_m, y_m, z_m) with the camera looking straight down. TCP axes are the
// camera's optical frame (as OpenCV): z = viewing direction = −z of the frame the point is
// given in, x = image right, y = image DOWN. yaw_rad is the heading of IMAGE-UP (= −TCP y):
//   image up = (cos yaw, sin yaw, 0), image right = TCP x = (sin yaw, −cos yaw, 0),
// the convention of sim_publisher/camera/camera_config.h (a non-mirrored top view).
Eigen::Isometry3d tool_down_pose(double x_m, double y_m, double z_m, double yaw_rad);

// Heading of image-up of a TCP pose, in (−π, π]; the inverse of tool_down_pose's yaw.
double tool_yaw_rad(const Eigen::Isometry3d& tcp);

// angle_rad + k·2π closest to reference_rad: keeps an accumulated heading (e.g. of a spiral)
// continuous when the new heading comes from atan2.
double nearest_equivalent_angle(double angle_rad, double reference_rad);

JointVector clamp_to_limits(const RobotModel& model, const JointVector& q);

// Joint torques (N·m) that hold the arm still at q against gravity `gravity_base_m_s2` (given in
// the base frame, e.g. (0, 0, −9.81) for an upright base).
JointVector gravity_holding_torques(const RobotModel& model, const JointVector& q,
                                    const Eigen::Vector3d& gravity_base_m_s2);

}  // namespace vpf::sim
