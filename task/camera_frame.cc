#include "task/camera_frame.h"

#include <cmath>

namespace vpf::task {

Eigen::Vector2d image_up(double yaw_rad) { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }

Eigen::Vector2d image_right(double yaw_rad) { return {std::sin(yaw_rad), -std::cos(yaw_rad)}; }

Eigen::Vector2d camera_to_workbench(const Eigen::Vector2d& step_camera_m, double yaw_rad) {
  return step_camera_m.x() * image_right(yaw_rad) + step_camera_m.y() * image_up(yaw_rad);
}

Eigen::Vector2d workbench_to_camera(const Eigen::Vector2d& step_workbench_m, double yaw_rad) {
  return {step_workbench_m.dot(image_right(yaw_rad)), step_workbench_m.dot(image_up(yaw_rad))};
}

}  // namespace vpf::task
