#include "sim_publisher/env/servo_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vpf::sim {

double braking_speed_m_s(double distance_m, double accel_m_s2, double cycle_s) {
  if (!(distance_m > 0)) return 0;
  // Braking from v covers the speeds v, v - u, ..., v - m u (u = a dt, the last in (0, u]),
  // one cycle each: dt ((m + 1) v - u m (m + 1) / 2) = d. For the m of the answer,
  // g(m) = v - m u = d / ((m + 1) dt) - u m / 2 lies in (0, u]; g falls as m grows.
  const double u = accel_m_s2 * cycle_s;
  auto last_speed = [&](double m) { return distance_m / ((m + 1) * cycle_s) - u * m / 2; };
  double m = std::floor(std::sqrt(2.0 * distance_m / (u * cycle_s)));  // continuous estimate
  for (int i = 0; i < 64; ++i) {
    if (last_speed(m) > u)
      m += 1;
    else if (m > 0 && last_speed(m) <= 0)
      m -= 1;
    else
      break;
  }
  return last_speed(m) + m * u;
}

Eigen::Vector2d setpoint_velocity(const Eigen::Vector2d& to_goal_m, const Eigen::Vector2d& velocity_m_s,
                                  const ServoParams& p) {
  const double distance_m = to_goal_m.norm();
  Eigen::Vector2d wanted = Eigen::Vector2d::Zero();
  if (distance_m > 1e-12) {
    double speed = distance_m / p.cycle_s;  // land on the goal this cycle at the most
    if (p.max_accel_m_s2 > 0) speed = std::min(speed, braking_speed_m_s(distance_m, p.max_accel_m_s2, p.cycle_s));
    if (p.max_speed_m_s > 0) speed = std::min(speed, p.max_speed_m_s);
    wanted = to_goal_m * (speed / distance_m);
  }
  Eigen::Vector2d change = wanted - velocity_m_s;
  const double max_change = p.max_accel_m_s2 * p.cycle_s;
  if (p.max_accel_m_s2 > 0 && change.norm() > max_change) change *= max_change / change.norm();
  Eigen::Vector2d v = velocity_m_s + change;
  // Scaling onto the speed ball never moves v further from the previous velocity.
  if (p.max_speed_m_s > 0 && v.norm() > p.max_speed_m_s) v *= p.max_speed_m_s / v.norm();
  return v;
}

double lag_fraction(double cycle_s, double tau_s) { return tau_s > 0 ? 1.0 - std::exp(-cycle_s / tau_s) : 1.0; }

ServoModel::ServoModel(const ServoParams& params) : params_(params), lag_(lag_fraction(params.cycle_s, params.tau_s)) {
  if (!(params.cycle_s > 0)) throw std::invalid_argument("ServoParams: cycle_s must be > 0");
}

void ServoModel::reset(const PlanarPose& pose) {
  setpoint_ = measured_ = pose;
  velocity_m_s_.setZero();
}

void ServoModel::cycle(const PlanarPose& goal) {
  velocity_m_s_ = setpoint_velocity(goal.position_m() - setpoint_.position_m(), velocity_m_s_, params_);
  setpoint_.x_m += velocity_m_s_.x() * params_.cycle_s;
  setpoint_.y_m += velocity_m_s_.y() * params_.cycle_s;
  double turn_rad = goal.yaw_rad - setpoint_.yaw_rad;
  if (params_.max_turn_rad_s > 0) {
    const double max_turn_rad = params_.max_turn_rad_s * params_.cycle_s;
    turn_rad = std::clamp(turn_rad, -max_turn_rad, max_turn_rad);
  }
  setpoint_.yaw_rad += turn_rad;
  measured_.x_m += (setpoint_.x_m - measured_.x_m) * lag_;
  measured_.y_m += (setpoint_.y_m - measured_.y_m) * lag_;
  measured_.yaw_rad += (setpoint_.yaw_rad - measured_.yaw_rad) * lag_;
}

}  // namespace vpf::sim
