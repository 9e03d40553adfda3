#include "trainer/policy/path_expert.h"

#include <algorithm>

namespace vpf::policy {

PathExpert::PathExpert(task::Path travel_order) : path_(std::move(travel_order)) {}

Eigen::Vector2d PathExpert::operator()(const msg::Observation& obs, const Eigen::Vector2d&) {
  const std::size_t k = obs.key().step();
  if (k == 0) goal_m_ = Eigen::Vector2d(obs.tcp().x_m(), obs.tcp().y_m());
  const std::size_t target = std::min(k + 1, path_.waypoints_m.size() - 1);
  const Eigen::Vector2d step_m = path_.waypoints_m[target] - goal_m_;
  goal_m_ += step_m;
  return step_m;
}

PathExpert path_expert_for(const std::string& spec, const task::PathOptions& options, int direction, uint64_t seed) {
  return PathExpert(task::in_direction(task::load_task_path(task::resolved_path_spec(spec, seed), options), direction));
}

}  // namespace vpf::policy
