#pragma once
// The arm as a Bullet Featherstone multibody (fixed base) in its own dynamics world, driven
// by one position servo per joint. Bullet stays behind this header (pimpl): callers see
// Eigen doubles only, whatever btScalar is (Debian's Bullet is single precision).
//
// World frame = workbench frame (z up, gravity −z). The base sits at
// placement.base_in_workbench. No colliders: the arm is a pure dynamics model.
//
// Servo: every sub-step the target is the straight-line interpolation between the previous
// and the new joint target; each joint motor is asked for the interpolated velocity plus
// `servo_position_gain` of the remaining position error per sub-step, with its impulse capped
// by the URDF effort limit × sub-step. Targets are clamped to the joint limits, and a target
// further than the axis speed limits allow in one control step is approached at the fastest
// uniform rate (the direction in joint space is kept).

#include <memory>

#include <Eigen/Geometry>

#include "sim_publisher/robot/placement.h"
#include "sim_publisher/robot/robot_model.h"

namespace vpf::sim {

struct PhysicsConfig {
  double control_step_s = 0.032;     // paper §2: the basic time step
  int substeps = 8;                  // 4 ms physics steps (measured: ≈ 80 µs per control step)
  double gravity_m_s2 = 9.81;        // paper §2
  double servo_position_gain = 1.0;  // fraction of the position error removed per sub-step
  // The six motors are coupled through the mass matrix; 10 Gauss–Seidel sweeps keep the
  // tracking error < 1 µm at ≈ 80 µs per control step (3: 15–30 µm).
  int solver_iterations = 10;
};

struct JointState {
  JointVector position_rad = JointVector::Zero();
  JointVector velocity_rad_s = JointVector::Zero();
  JointVector torque_nm = JointVector::Zero();  // motor torques, averaged over the last step
  // |τ_i · ω_i| per axis (W): mechanical power at each motor's output.
  JointVector mechanical_power_w() const { return torque_nm.cwiseProduct(velocity_rad_s).cwiseAbs(); }
};

class BulletRobot {
 public:
  // Keeps a copy of the model. Starts at placement.home_q, at rest.
  // Throws std::invalid_argument for control_step_s ≤ 0 or substeps < 1.
  BulletRobot(const RobotModel& model, const RobotPlacement& placement, const PhysicsConfig& config = {});
  ~BulletRobot();
  BulletRobot(const BulletRobot&) = delete;
  BulletRobot& operator=(const BulletRobot&) = delete;

  // Teleports to q (clamped to the limits) with zero velocity; the servo then holds q.
  void reset(const JointVector& q);
  // Advances one control step towards q_target (see the servo above).
  void step(const JointVector& q_target);

  // Joint positions, velocities and torques after the last step (torques zero after reset).
  JointState state() const;
  // TCP pose in the workbench frame, from Bullet's joint positions.
  Eigen::Isometry3d tcp_in_workbench() const;
  double time_s() const { return time_s_; }
  const RobotModel& model() const { return model_; }
  const PhysicsConfig& config() const { return config_; }

 private:
  struct World;  // Bullet objects
  RobotModel model_;
  RobotPlacement placement_;
  PhysicsConfig config_;
  std::unique_ptr<World> world_;
  JointVector commanded_q_ = JointVector::Zero();  // the servo's reference at the end of a step
  JointVector torque_nm_ = JointVector::Zero();
  double time_s_ = 0.0;
};

}  // namespace vpf::sim
