#include "task/path/path_validation.h"

#include <charconv>
#include <cmath>

namespace vpf::task {

namespace {

// Shortest form that reads back as the same double: a message shows the value the file held.
std::string number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string point_text(std::size_t index, const Eigen::Vector2d& p) {
  return "waypoint " + std::to_string(index) + " (x_m=" + number(p.x()) + ", y_m=" + number(p.y()) + ")";
}

}  // namespace

void validate_path(const Path& path, const PathLimits& limits, const std::string& where,
                   const std::vector<std::size_t>& source_lines) {
  const auto& points = path.waypoints_m;
  if (!source_lines.empty() && source_lines.size() != points.size()) {
    throw std::invalid_argument("validate_path: " + std::to_string(source_lines.size()) + " source lines for " +
                                std::to_string(points.size()) + " waypoints");
  }
  // "where:LINE: " when the line is known, else "where: ".
  const auto at = [&](std::size_t index) {
    return source_lines.empty() ? where + ": " : where + ":" + std::to_string(source_lines[index]) + ": ";
  };

  if (points.size() < limits.min_waypoints) {
    const std::string prefix = source_lines.empty() ? where + ": " : at(points.size() - 1);  // the last data line
    throw PathError(prefix + "path has " + std::to_string(points.size()) + " waypoint(s), needs at least " +
                    std::to_string(limits.min_waypoints));
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d& p = points[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
      throw PathError(at(i) + point_text(i, p) + " is not a finite number");
    }
    if ((p.array() < limits.area_min_m.array()).any() || (p.array() > limits.area_max_m.array()).any()) {
      throw PathError(at(i) + point_text(i, p) + " is outside the workbench area x in [" +
                      number(limits.area_min_m.x()) + ", " + number(limits.area_max_m.x()) + "], y in [" +
                      number(limits.area_min_m.y()) + ", " + number(limits.area_max_m.y()) + "] m");
    }
    if (limits.reachable && !limits.reachable(p)) {
      throw PathError(at(i) + point_text(i, p) + " is not reachable by the robot");
    }
  }
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double spacing_m = (points[i] - points[i - 1]).norm();
    if (spacing_m < limits.min_spacing_m) {
      throw PathError(at(i) + point_text(i, points[i]) + " is " + number(spacing_m) + " m from waypoint " +
                      std::to_string(i - 1) + ", closer than the minimum spacing " + number(limits.min_spacing_m) +
                      " m (duplicate point?)");
    }
    if (spacing_m > limits.max_spacing_m) {
      throw PathError(at(i) + point_text(i, points[i]) + " is " + number(spacing_m) + " m from waypoint " +
                      std::to_string(i - 1) + ", further than the maximum spacing " + number(limits.max_spacing_m) +
                      " m (resample the path?)");
    }
  }
}

}  // namespace vpf::task
