#include "trainer/learning/ppo_rollout.h"

#include <cstdlib>
#include <cstring>

#include "trainer/data/expert_samples.h"

namespace vpf::trainer {

RolloutBuffer::RolloutBuffer(int64_t capacity, int64_t env_count)
    : capacity_(capacity),
      pixels_(static_cast<size_t>(capacity) * kImageBytes),
      actions_(static_cast<size_t>(capacity) * kActionDims),
      means_(static_cast<size_t>(capacity) * kActionDims),
      states_(static_cast<size_t>(capacity) * kCriticStateDims),
      cues_(static_cast<size_t>(capacity) * kCueDims),
      log_probs_(capacity),
      values_(capacity),
      rewards_(capacity),
      distances_m_(capacity),
      bootstrap_(capacity),
      ends_(capacity),
      next_(capacity, -1),
      last_of_env_(env_count, -1),
      episode_of_(capacity) {}

void RolloutBuffer::add(const Transition& t, const uint8_t* pixels, float reward, float distance_m, StepEnd end) {
  if (size_ >= capacity_ || t.env_index >= last_of_env_.size()) std::abort();  // caller's invariant
  const int64_t i = size_++;
  std::memcpy(pixels_.data() + i * kImageBytes, pixels, kImageBytes);
  actions_[i * kActionDims + 0] = t.action[0];
  actions_[i * kActionDims + 1] = t.action[1];
  means_[i * kActionDims + 0] = t.mean[0];
  means_[i * kActionDims + 1] = t.mean[1];
  std::memcpy(states_.data() + i * kCriticStateDims, t.state.data(), sizeof(CriticState));
  std::memcpy(cues_.data() + i * kCueDims, t.cue.data(), sizeof(DirectionCue));
  log_probs_[i] = t.log_prob;
  values_[i] = t.value;
  rewards_[i] = reward;
  distances_m_[i] = distance_m;
  ends_[i] = end;
  next_[i] = -1;
  bootstrap_[i] = 0;
  episode_of_[i] = t.episode;
  // Link after the previous step of the same env episode if it is still open.
  const int64_t prev = last_of_env_[t.env_index];
  if (prev >= 0 && ends_[prev] == StepEnd::none && episode_of_[prev] == t.episode) next_[prev] = i;
  last_of_env_[t.env_index] = i;
}

void RolloutBuffer::clear() {
  size_ = 0;
  for (int64_t& last : last_of_env_) last = -1;
}

}  // namespace vpf::trainer
