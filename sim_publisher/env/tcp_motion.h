#pragma once
// How an action moves the TCP on the workbench plane: frame conversion, the speed
// limit and the camera heading. Pure functions, no robot: the robot then follows
// the resulting pose through inverse kinematics.

#include <cstdint>

#include <Eigen/Core>

#include "sim_publisher/env/sim_config.h"
#include "task/camera_frame.h"  // camera_to_workbench, workbench_to_camera

namespace vpf::sim {

struct PlanarPose {  // TCP on the workbench; yaw = heading of the camera's image-up axis
  double x_m = 0, y_m = 0, yaw_rad = 0;
  Eigen::Vector2d position_m() const { return {x_m, y_m}; }
};

// Shortens a step longer than max_step_m, keeping its direction.
Eigen::Vector2d limit_step(const Eigen::Vector2d& step_m, double max_step_m);

// Wraps an angle difference to (-pi, pi].
double wrap_angle_rad(double angle_rad);

struct MotionLimits {
  double max_step_m;    // speed limit x control step
  double max_turn_rad;  // yaw rate limit x control step
};
MotionLimits motion_limits(const SimConfig& config);

// Start-pose jitter [ours]: real runs never start exactly on the first waypoint. The pose
// is moved across the path (along the normal of its first segment, heading path_heading_rad)
// by a uniform offset in +-lateral_m and turned by a uniform angle in +-yaw_rad, both drawn
// from the episode seed alone, so a run repeats per seed and differs across seeds.
// Zero jitter returns the pose unchanged.
PlanarPose jittered_start(const PlanarPose& on_path, double path_heading_rad, const StartJitter& jitter, uint64_t seed);

// The pose after a (workbench-frame) step. follow: yaw turns toward the step's
// direction; action: yaw turns by dyaw_rad; fixed: yaw unchanged. Turns are limited.
PlanarPose advance(const PlanarPose& pose, const Eigen::Vector2d& step_workbench_m, double dyaw_rad,
                   HeadingMode heading, const MotionLimits& limits);

}  // namespace vpf::sim
