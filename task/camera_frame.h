#pragma once
// The camera's frame on the workbench: the convention the simulation renders with, the
// gateway turns actions with and the trainer's actions are expressed in. The camera looks
// straight down; yaw_rad is the heading of its IMAGE-UP direction in the workbench frame:
//   image up    = ( cos yaw,  sin yaw)
//   image right = ( sin yaw, -cos yaw)
// so yaw = pi/2 shows the bench as seen from above (image up = +y, image right = +x), and a
// camera facing the direction of travel has "forward" along image up (paper §1). A step in
// the camera frame is (x along image right, y along image up).

#include <Eigen/Core>

namespace vpf::task {

Eigen::Vector2d image_up(double yaw_rad);
Eigen::Vector2d image_right(double yaw_rad);

Eigen::Vector2d camera_to_workbench(const Eigen::Vector2d& step_camera_m, double yaw_rad);
Eigen::Vector2d workbench_to_camera(const Eigen::Vector2d& step_workbench_m, double yaw_rad);

}  // namespace vpf::task
