#include "trainer/learning/reward_shaping.h"

#include "pipeline/errors.h"

namespace vpf::trainer {
namespace {
constexpr double kBestBand_m = 0.01;  // paper Eq. 9: the +10 band
}  // namespace

RewardKind reward_kind_from(const std::string& name) {
  if (name == "eq9") return RewardKind::eq9;
  if (name == "graded") return RewardKind::graded;
  throw UsageError("reward must be eq9 or graded; got '" + name + "'");
}

double learner_reward(RewardKind kind, double env_reward, double distance_m) {
  if (kind == RewardKind::eq9 || !(distance_m < kBestBand_m)) return env_reward;
  return 10.0 - 5.0 * distance_m / kBestBand_m;
}

}  // namespace vpf::trainer
