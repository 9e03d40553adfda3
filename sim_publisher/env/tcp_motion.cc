#include "sim_publisher/env/tcp_motion.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "sim_publisher/camera/camera_config.h"

namespace vpf::sim {

Eigen::Vector2d limit_step(const Eigen::Vector2d& step_m, double max_step_m) {
  const double length_m = step_m.norm();
  if (!(length_m > max_step_m)) return step_m;
  return step_m * (max_step_m / length_m);
}

double wrap_angle_rad(double angle_rad) {
  double wrapped = std::remainder(angle_rad, 2.0 * M_PI);
  return wrapped <= -M_PI ? wrapped + 2.0 * M_PI : wrapped;
}

MotionLimits motion_limits(const SimConfig& config) {
  return {config.max_speed_m_s * config.control_step_s, config.max_turn_rad_s * config.control_step_s};
}

PlanarPose advance(const PlanarPose& pose, const Eigen::Vector2d& step_workbench_m, double dyaw_rad,
                   HeadingMode heading, const MotionLimits& limits) {
  const Eigen::Vector2d step = limit_step(step_workbench_m, limits.max_step_m);
  PlanarPose next{pose.x_m + step.x(), pose.y_m + step.y(), pose.yaw_rad};
  double turn_rad = 0;
  if (heading == HeadingMode::follow && step.norm() > 1e-6) {
    turn_rad = wrap_angle_rad(std::atan2(step.y(), step.x()) - pose.yaw_rad);
  } else if (heading == HeadingMode::action) {
    turn_rad = dyaw_rad;
  }
  // Yaw is kept continuous (not wrapped) so the wrist never flips between +pi and -pi.
  next.yaw_rad += std::clamp(turn_rad, -limits.max_turn_rad, limits.max_turn_rad);
  return next;
}

PlanarPose jittered_start(const PlanarPose& on_path, double path_heading_rad, const StartJitter& jitter,
                          uint64_t seed) {
  if (jitter.lateral_m <= 0 && jitter.yaw_rad <= 0) return on_path;
  std::seed_seq start_seed{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), 0x57A127u};
  std::mt19937 rng(start_seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double lateral_m = jitter.lateral_m * unit(rng);
  const double dyaw_rad = jitter.yaw_rad * unit(rng);
  PlanarPose p = on_path;
  p.x_m += -std::sin(path_heading_rad) * lateral_m;  // the path's left normal
  p.y_m += std::cos(path_heading_rad) * lateral_m;
  p.yaw_rad += dyaw_rad;
  return p;
}

}  // namespace vpf::sim
