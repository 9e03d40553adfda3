#include "sim_publisher/camera/workbench.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim_publisher/camera/line_raster.h"

namespace vpf::sim {
namespace {

void check_style(const WorkbenchStyle& style) {
  if (!(style.pixels_per_m > 0.0) || !(style.width_m > 0.0) || !(style.height_m > 0.0)) {
    throw std::invalid_argument("draw_workbench: pixels_per_m, width_m and height_m must be > 0");
  }
  if (!(style.line_width_m > 0.0)) {
    throw std::invalid_argument("draw_workbench: line_width_m must be > 0");
  }
  // 1.2 m × 1.04 m at 1 px/mm is 3.7 MB; refuse sizes that can only be a unit mistake.
  if (style.width_m * style.pixels_per_m > 32768.0 || style.height_m * style.pixels_per_m > 32768.0) {
    throw std::invalid_argument("draw_workbench: texture over 32768 px wide or high");
  }
}

}  // namespace

WorkbenchTexture draw_workbench(const task::Path& path, const WorkbenchStyle& style) {
  check_style(style);
  const int cols = static_cast<int>(std::lround(style.width_m * style.pixels_per_m));
  const int rows = static_cast<int>(std::lround(style.height_m * style.pixels_per_m));

  WorkbenchTexture texture;
  texture.rgb = cv::Mat(rows, cols, CV_8UC3, cv::Scalar(style.background_rgb));
  texture.pixels_per_m = style.pixels_per_m;
  // Pixel-centre convention: the texture spans [-0.5, cols - 0.5], its centre is (cols-1)/2.
  texture.origin_px = {0.5 * (cols - 1), 0.5 * (rows - 1)};
  texture.outside_rgb = style.background_rgb;

  std::vector<Eigen::Vector2d> points_px;
  points_px.reserve(path.waypoints_m.size());
  for (const Eigen::Vector2d& waypoint : path.waypoints_m) {
    if (!waypoint.allFinite()) {
      throw std::invalid_argument("draw_workbench: path '" + path.name + "' has a non-finite waypoint");
    }
    points_px.push_back(texture.to_pixel(waypoint));
  }
  paint_polyline(texture.rgb, points_px, style.line_width_m * style.pixels_per_m, style.line_rgb);
  return texture;
}

WorkbenchTexture load_workbench_image(const std::string& file, double pixels_per_m, Eigen::Vector2d origin_px) {
  if (!(pixels_per_m > 0.0)) {
    throw std::invalid_argument("load_workbench_image: pixels_per_m must be > 0 for '" + file + "'");
  }
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw std::runtime_error("load_workbench_image: workbench image '" + file + "' does not exist or is not a file");
  }
  // imread returns an empty Mat (it does not throw) for unreadable, corrupt or empty files.
  cv::Mat bgr = cv::imread(file, cv::IMREAD_COLOR);
  if (bgr.empty()) {
    throw std::runtime_error("load_workbench_image: workbench image '" + file +
                             "' could not be read or decoded (empty, corrupt or not an image)");
  }
  WorkbenchTexture texture;
  cv::cvtColor(bgr, texture.rgb, cv::COLOR_BGR2RGB);
  texture.pixels_per_m = pixels_per_m;
  texture.origin_px = origin_px;
  texture.outside_rgb.reset();  // surroundings of a photo are unknown: repeat its edge
  return texture;
}

}  // namespace vpf::sim
