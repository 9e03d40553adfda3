#pragma once
// The robot's Cartesian servo as a realism profile models it (realism.h), apart from the
// robot: every RSI cycle the set-point moves toward the goal with bounded acceleration and
// speed (a trapezoid in time along a straight move, braking so as to stop on the goal), and
// the measured TCP follows the set-point with a first-order lag (time constant tau_s).
// Yaw: the set-point turns toward the goal's yaw within max_turn_rad_s; the measured yaw
// lags it like the position. Goals are planar poses with a continuous (unwrapped) yaw.
//
// Contract: reset() puts set-point and measured pose at rest on a pose; each cycle() then
// advances one cycle_s. Limits of 0 mean unlimited; tau_s = 0 means measured = set-point.
// Pure: no robot, no clock, no allocation.

#include <Eigen/Core>

#include "sim_publisher/env/tcp_motion.h"

namespace vpf::sim {

struct ServoParams {
  double cycle_s = 0.004;     // > 0
  double max_speed_m_s = 0;   // 0 = unlimited
  double max_accel_m_s2 = 0;  // 0 = unlimited
  double max_turn_rad_s = 0;  // 0 = unlimited
  double tau_s = 0;           // 0 = no lag
};

// The set-point velocity for the next cycle, from the current one: toward the goal at the
// fastest speed from which braking by max_accel per cycle still stops on it (and never past
// it in this cycle), changed by at most max_accel x cycle_s, then clamped to max_speed.
Eigen::Vector2d setpoint_velocity(const Eigen::Vector2d& to_goal_m, const Eigen::Vector2d& velocity_m_s,
                                  const ServoParams& params);

// Braking speed, exact in discrete time (each cycle moves at that cycle's new speed): the
// fastest v from which slowing by a dt per cycle stops exactly on a point `distance` away.
// From it one cycle leaves a distance whose braking speed is v - a dt.
double braking_speed_m_s(double distance_m, double accel_m_s2, double cycle_s);

// Fraction of the remaining error a first-order lag removes in one cycle: 1 - exp(-dt / tau).
double lag_fraction(double cycle_s, double tau_s);

class ServoModel {
 public:
  explicit ServoModel(const ServoParams& params);  // throws std::invalid_argument for cycle_s <= 0
  void reset(const PlanarPose& pose);
  void cycle(const PlanarPose& goal);  // one RSI cycle toward goal

  const PlanarPose& setpoint() const { return setpoint_; }
  const PlanarPose& measured() const { return measured_; }
  const Eigen::Vector2d& velocity_m_s() const { return velocity_m_s_; }  // of the set-point
  const ServoParams& params() const { return params_; }

 private:
  ServoParams params_;
  double lag_ = 1.0;
  PlanarPose setpoint_, measured_;
  Eigen::Vector2d velocity_m_s_ = Eigen::Vector2d::Zero();
};

}  // namespace vpf::sim
