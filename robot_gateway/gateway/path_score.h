#pragma once
// Rewards for the real robot: where the TCP stands relative to a known path, the same
// Eq. 9 reward and Eq. 10 distance the simulation reports. Optional: a gateway without a
// path reports NaN distances and zero rewards, and episodes end only at the step limit.

#include <optional>
#include <string>

#include <Eigen/Core>

#include "sim_publisher/path/path.h"
#include "sim_publisher/path/path_geometry.h"

namespace vpf::gateway {

struct StepScore {
  double distance_m = 0, reward = 0, progress = 0;
  bool complete = false, off_track = false;
};

class PathScore {
 public:
  // `path` in travel order, workbench metres.
  PathScore(const sim::Path& path, double off_track_m);
  StepScore score(const Eigen::Vector2d& tcp_workbench_m);
  // Where a pose stands relative to the path, around the progress reached (vpf/path_state).
  sim::PathRelativePose relative(const Eigen::Vector2d& tcp_workbench_m, double heading_rad) const;
  void restart() { arc_length_m_ = 0; }

 private:
  sim::PathIndex index_;
  double off_track_m_;
  double arc_length_m_ = 0;
};

// "train", "test" or a CSV file; direction -1 reverses it. Throws InputError.
sim::Path load_gateway_path(const std::string& spec, int direction);

}  // namespace vpf::gateway
