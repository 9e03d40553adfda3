#pragma once
// A path drawn on the workbench: an ordered polyline of waypoints.
// Workbench frame: metres, origin at the workbench centre, x right, y up (paper §3).

#include <algorithm>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace vpf::task {

struct Path {
  std::string name;                          // "train", "test", or the CSV file it came from
  std::vector<Eigen::Vector2d> waypoints_m;  // in travel order for direction "+x"
};

// The same line travelled the other way: direction "-x" of the paper (paper §7 runs every
// test both ways). The name is kept, because it still names the same drawn line; the
// direction travels separately (env_command's reset carries it).
inline Path reversed(const Path& path) {
  Path out{path.name, path.waypoints_m};
  std::reverse(out.waypoints_m.begin(), out.waypoints_m.end());
  return out;
}

}  // namespace vpf::task
