#pragma once
// The realistic cell's motion in the simulation, made of the robot gateway's own parts: the
// motion limiter that turns each action into per-cycle RSI corrections within the speed,
// acceleration and turn limits (robot_gateway/rsi/motion_limiter.h), and the arm those
// corrections move, with RSI's correction delay and the servo lag (arm_model.h). So the sim
// moves the TCP as `vpf gateway` + a KR 6 (or `vpf rsi-emulator`) do, cycle for cycle.
//
// Frames: the workbench stands in for the robot base (x, y in mm; z 0), and A is the yaw in
// degrees from the episode's start yaw, so the limiter's A range of +-360 deg is two turns
// either way, as on a robot whose A6 starts in the middle of its range.
// Contract: reset() at rest on a pose; command() an action (a step from the current goal, a
// turn); cycle() one RSI cycle in the gateway's order (the arm advances, the controller
// reports, the limiter answers, the arm takes the correction).

#include <memory>

#include <Eigen/Core>

#include "robot_gateway/rsi/arm_model.h"
#include "robot_gateway/rsi/motion_limiter.h"
#include "sim_publisher/env/realism.h"
#include "sim_publisher/env/tcp_motion.h"

namespace vpf::sim {

struct CellMotionParams {
  gateway::MotionLimits limits;
  gateway::ArmParams arm;
  gateway::SettleTolerances settle;
};

// A profile's cell: its limits (0 = the most the gateway allows), arm and settle tolerances.
CellMotionParams cell_motion_params(const RealismProfile& profile);

class CellMotion {
 public:
  explicit CellMotion(const CellMotionParams& params);  // throws std::invalid_argument
  void reset(const PlanarPose& pose);
  void command(const Eigen::Vector2d& step_m, double turn_rad);
  void cycle();

  bool settled() const;         // as the gateway's settle mode decides a step is done
  PlanarPose measured() const;  // RIst
  PlanarPose goal() const;      // where the last action leads, as the limiter resolved it
  double time_s() const { return time_s_; }
  double cycle_s() const { return params_.limits.cycle_s; }

 private:
  PlanarPose to_pose(const gateway::CartesianPose& p) const;

  CellMotionParams params_;
  gateway::MotionLimiter limiter_;
  gateway::ArmModel arm_;
  gateway::RobotFrame frame_;
  double yaw0_rad_ = 0;
  double time_s_ = 0;
};

}  // namespace vpf::sim
