#pragma once
// The rules of one episode, apart from the robot: after each step, how far the TCP
// is from the path (Eq. 10), its reward (Eq. 9), how far along the path it got, and
// whether the episode ends (path complete, off track, step limit) [ours: paper §5
// leaves the end conditions open]. Also the episode's totals.

#include <cstdint>
#include <memory>

#include <Eigen/Core>

#include "idl/vpf_topics.h"
#include "task/path/path_geometry.h"
#include "task/path/reward.h"

namespace vpf::task {

struct EpisodeRules {
  double off_track_m = 0.1;
  uint32_t max_steps = 1000;
  double completion_tolerance_m = 0.01;
  // Progress is searched this far around the previous arc length, so a path that
  // comes back near itself never makes progress jump to another branch.
  double progress_window_m = 0.1;
  RewardTable reward;
};

// The step limit of an episode on a path when none is given [ours]: three times the steps a
// policy moving at the usual speed needs, 3 x length / kUsualStep_m (15 mm: the training
// path's mean waypoint spacing, what SL policies learn to advance per step), and never fewer
// than waypoints + 10, so the expert (one step per waypoint) always has room. Based on the
// length, not the waypoint count, so a densely or sparsely sampled CSV of the same path gets
// the same limit, and a slow policy ends at the limit on any path.
constexpr double kUsualStep_m = 0.015;
uint32_t default_max_steps(double path_length_m, size_t waypoint_count);

struct StepOutcome {
  double distance_m = 0;  // Eq. 10: to the nearest point of the whole polyline
  double reward = 0;      // Eq. 9
  double progress = 0;    // arc length reached / path length
  msg::EndReason reason = msg::END_NONE;
  bool ended() const { return reason != msg::END_NONE; }
};

class EpisodeTracker {
 public:
  void begin(const Path& path, const EpisodeRules& rules, const Eigen::Vector2d& start_m);
  StepOutcome on_step(const Eigen::Vector2d& tcp_m, double step_duration_s, double step_energy_j);
  void stop();  // ended from outside (a reset or shutdown mid-episode)

  uint32_t steps() const { return steps_; }
  double total_reward() const { return total_reward_; }
  double mean_distance_m() const { return steps_ ? distance_sum_m_ / steps_ : 0.0; }
  double energy_j() const { return energy_j_; }
  double duration_s() const { return duration_s_; }
  double arc_length_m() const { return arc_length_m_; }
  msg::EndReason end_reason() const { return reason_; }
  bool ended() const { return reason_ != msg::END_NONE; }
  const PathIndex& path_index() const { return *index_; }
  double progress_window_m() const { return rules_.progress_window_m; }

 private:
  std::unique_ptr<PathIndex> index_;
  EpisodeRules rules_;
  uint32_t steps_ = 0;
  double total_reward_ = 0, distance_sum_m_ = 0, energy_j_ = 0, duration_s_ = 0, arc_length_m_ = 0;
  msg::EndReason reason_ = msg::END_NONE;
};

}  // namespace vpf::task
