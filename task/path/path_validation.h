#pragma once
// What makes a path usable by the simulation, checked in one place for paths from CSV files,
// the built-in paths and generated ones. Bad input gets one clear message naming where.

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "task/path/path.h"

namespace vpf::task {

// A path (or its file) is not usable; what() names the source, the line or waypoint, and
// the problem, e.g. "bench.csv:7: waypoint 5 (x_m=0.61, y_m=0.1) is outside ...".
class PathError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PathLimits {
  // A path needs at least one step to follow.
  std::size_t min_waypoints = 2;
  // Closer than this counts as a duplicate point: the step direction is undefined.
  double min_spacing_m = 0.001;
  // Further than this is a hole in the path; 5 cm is half a camera footprint [ours].
  double max_spacing_m = 0.05;
  // The drawable area of the workbench (workbench frame, metres).
  Eigen::Vector2d area_min_m{-0.5, -0.42};
  Eigen::Vector2d area_max_m{0.5, 0.42};
  // Optional extra test, e.g. the robot's inverse kinematics at the working height; empty =
  // no test. A lambda taking Eigen::Vector2d by value converts to this as well.
  std::function<bool(const Eigen::Vector2d&)> reachable;
};

// Throws PathError for the first problem found, checking in order: number of waypoints,
// finite coordinates, inside the area, reachable, then each spacing. `where` prefixes the
// message ("train", a file name). If source_lines is given (one line number per waypoint,
// as a CSV reader knows them), problems are reported as "where:LINE: waypoint I ..."
// instead of "where: waypoint I ...".
void validate_path(const Path& path, const PathLimits& limits, const std::string& where,
                   const std::vector<std::size_t>& source_lines = {});

}  // namespace vpf::task
