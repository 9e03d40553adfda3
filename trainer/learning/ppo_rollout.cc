#include "trainer/learning/ppo_rollout.h"

#include <cstdlib>
#include <cstring>

#include "pipeline/demand.h"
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
      previous_(capacity, -1),
      last_of_env_(env_count, -1),
      episode_of_(capacity) {}

void RolloutBuffer::add(const Transition& t, const uint8_t* pixels, float reward, float distance_m, StepEnd end) {
  VPF_DEMAND(size_ < capacity_ && t.env_index < last_of_env_.size(),
             "the collector adds to a buffer with room, for a known env");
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
  next_[i] = previous_[i] = -1;
  bootstrap_[i] = 0;
  episode_of_[i] = t.episode;
  // Link after the previous step of the same env episode if it is still open.
  const int64_t prev = last_of_env_[t.env_index];
  if (prev >= 0 && ends_[prev] == StepEnd::none && episode_of_[prev] == t.episode) {
    next_[prev] = i;
    previous_[i] = prev;
  }
  last_of_env_[t.env_index] = i;
}

int64_t RolloutBuffer::drop_open_episode(uint32_t env_index) {
  const int64_t last = last_of_env_.at(env_index);
  if (last < 0 || ends_[last] != StepEnd::none) return 0;
  std::vector<bool> dropped(static_cast<size_t>(size_), false);
  int64_t count = 0;
  for (int64_t i = last; i >= 0; i = previous_[i]) {
    dropped[i] = true;
    ++count;
  }
  // Compact in place: every kept step moves down to its new index.
  std::vector<int64_t> new_index(static_cast<size_t>(size_), -1);
  int64_t kept = 0;
  for (int64_t i = 0; i < size_; ++i) {
    if (dropped[i]) continue;
    new_index[i] = kept;
    if (kept != i) {
      std::memmove(pixels_.data() + kept * kImageBytes, pixels_.data() + i * kImageBytes, kImageBytes);
      for (int d = 0; d < kActionDims; ++d) {
        actions_[kept * kActionDims + d] = actions_[i * kActionDims + d];
        means_[kept * kActionDims + d] = means_[i * kActionDims + d];
      }
      for (int d = 0; d < kCriticStateDims; ++d)
        states_[kept * kCriticStateDims + d] = states_[i * kCriticStateDims + d];
      for (int d = 0; d < kCueDims; ++d) cues_[kept * kCueDims + d] = cues_[i * kCueDims + d];
      log_probs_[kept] = log_probs_[i];
      values_[kept] = values_[i];
      rewards_[kept] = rewards_[i];
      distances_m_[kept] = distances_m_[i];
      bootstrap_[kept] = bootstrap_[i];
      ends_[kept] = ends_[i];
      episode_of_[kept] = episode_of_[i];
      next_[kept] = next_[i];
      previous_[kept] = previous_[i];
    }
    ++kept;
  }
  const auto remap = [&](int64_t old) { return old < 0 ? old : new_index[old]; };
  for (int64_t i = 0; i < kept; ++i) {
    next_[i] = remap(next_[i]);
    previous_[i] = remap(previous_[i]);
  }
  for (int64_t& l : last_of_env_) l = remap(l);  // the env's own: -1 (its last step was dropped)
  size_ = kept;
  return count;
}

void RolloutBuffer::clear() {
  size_ = 0;
  for (int64_t& last : last_of_env_) last = -1;
}

}  // namespace vpf::trainer
