#include "task/path/reward.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vpf::task {

double step_reward(double distance_m, const RewardTable& table) {
  if (std::isnan(distance_m) || distance_m < 0.0) {
    throw std::invalid_argument("step_reward: distance must be >= 0, got " + std::to_string(distance_m));
  }
  // Strict "<" at every threshold, as Eq. 9 is written: exactly 0.01 m earns +5, not +10.
  if (distance_m < table.on_path_below_m) return table.on_path_reward;
  if (distance_m < table.close_below_m) return table.close_reward;
  if (distance_m < table.near_below_m) return table.near_reward;
  if (distance_m < table.off_below_m) return table.off_reward;
  return table.lost_reward;
}

}  // namespace vpf::task
