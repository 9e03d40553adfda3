#include "sim_publisher/camera/camera_config.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vpf::sim {

double footprint_for(double height_m, double fov_rad) {
  if (!(height_m > 0.0) || !(fov_rad > 0.0) || !(fov_rad < std::numbers::pi)) {
    throw std::invalid_argument("footprint_for: need height_m > 0 and 0 < fov_rad < pi");
  }
  return 2.0 * height_m * std::tan(0.5 * fov_rad);
}

Eigen::Vector2d workbench_to_image_px(const Eigen::Vector2d& point_m, double x_m, double y_m, double yaw_rad,
                                      const CameraConfig& config) {
  const double metres_per_px = config.footprint_m / config.resolution_px;
  const double centre_px = 0.5 * (config.resolution_px - 1);
  const Eigen::Vector2d offset_m = point_m - Eigen::Vector2d{x_m, y_m};
  return {centre_px + offset_m.dot(task::image_right(yaw_rad)) / metres_per_px,
          centre_px - offset_m.dot(task::image_up(yaw_rad)) / metres_per_px};
}

Eigen::Vector2d image_px_to_workbench(const Eigen::Vector2d& pixel, double x_m, double y_m, double yaw_rad,
                                      const CameraConfig& config) {
  const double metres_per_px = config.footprint_m / config.resolution_px;
  const double centre_px = 0.5 * (config.resolution_px - 1);
  const double right_m = (pixel.x() - centre_px) * metres_per_px;
  const double up_m = (centre_px - pixel.y()) * metres_per_px;
  return Eigen::Vector2d{x_m, y_m} + right_m * task::image_right(yaw_rad) + up_m * task::image_up(yaw_rad);
}

}  // namespace vpf::sim
