#include "task/episode_tracker.h"

#include <algorithm>
#include <cmath>

namespace vpf::task {

uint32_t default_max_steps(double path_length_m, size_t waypoint_count) {
  const double by_length = std::ceil(3.0 * path_length_m / kUsualStep_m);
  return static_cast<uint32_t>(std::max(by_length, static_cast<double>(waypoint_count + 10)));
}

void EpisodeTracker::begin(const Path& path, const EpisodeRules& rules, const Eigen::Vector2d& start_m) {
  index_ = std::make_unique<PathIndex>(path);
  rules_ = rules;
  steps_ = 0;
  total_reward_ = distance_sum_m_ = energy_j_ = duration_s_ = 0;
  reason_ = msg::END_NONE;
  arc_length_m_ = index_->project_near(start_m, 0.0, rules_.progress_window_m).arc_length_m;
}

StepOutcome EpisodeTracker::on_step(const Eigen::Vector2d& tcp_m, double step_duration_s, double step_energy_j) {
  StepOutcome outcome;
  const PathProjection nearest = index_->project(tcp_m);
  outcome.distance_m = nearest.distance_m;
  outcome.reward = step_reward(nearest.distance_m, rules_.reward);
  // Progress only moves forward: backing up does not undo it.
  const double reached_m = index_->project_near(tcp_m, arc_length_m_, rules_.progress_window_m).arc_length_m;
  arc_length_m_ = std::max(arc_length_m_, reached_m);
  outcome.progress = index_->length_m() > 0 ? arc_length_m_ / index_->length_m() : 1.0;

  ++steps_;
  total_reward_ += outcome.reward;
  distance_sum_m_ += outcome.distance_m;
  energy_j_ += step_energy_j;
  duration_s_ += step_duration_s;

  if (outcome.distance_m > rules_.off_track_m) {
    outcome.reason = msg::END_OFF_TRACK;
  } else if (arc_length_m_ >= index_->length_m() - rules_.completion_tolerance_m) {
    outcome.reason = msg::END_PATH_COMPLETE;
  } else if (steps_ >= rules_.max_steps) {
    outcome.reason = msg::END_STEP_LIMIT;
  }
  reason_ = outcome.reason;
  return outcome;
}

void EpisodeTracker::stop() {
  if (reason_ == msg::END_NONE) reason_ = msg::END_STOPPED;
}

}  // namespace vpf::task
