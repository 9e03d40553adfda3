#pragma once
// The PPO rollout buffer (paper §5: 1024 transitions), preallocated once with explicit
// shapes, filled by several envs at once. Each transition keeps what acting saw and did
// (image, the unclipped normalised action u, its log-prob and the critic's value) and
// what the env answered (reward, done / truncated). Transitions of one env episode are
// linked in order (next_in_episode), so GAE can run per env over an interleaved buffer.
// Torch-free: the update turns the arrays into tensors without copying (from_blob).

#include <array>
#include <cstdint>
#include <vector>

#include "trainer/data/direction_cue.h"

namespace vpf::trainer {

constexpr int kActionDims = 2;
// The path state an asymmetric critic sees beside the image [ours]: vpf/path_state's lateral
// offset, heading error, arc length to go and progress, scaled to O(1) (data/path_state_features.h).
// Zeros when the critic sees the image alone.
constexpr int kCriticStateDims = 4;
using CriticState = std::array<float, kCriticStateDims>;

enum class StepEnd : uint8_t {
  none,       // the episode goes on (or the buffer cut it: bootstrap from the next observation)
  terminal,   // done: path complete or off track; V(next) = 0
  truncated,  // step limit: bootstrap with an estimate of V(next) [see ppo_gae.h]
};

struct Transition {        // one step as acting saw it, before the env answered
  uint32_t env_index = 0;  // position in --env-ids
  uint32_t episode = 0, step = 0;
  std::array<float, kActionDims> action{};  // unclipped u in normalised space
  std::array<float, kActionDims> mean{};    // the policy's mean mu(s), normalised
  float log_prob = 0, value = 0;
  CriticState state{};  // what the critic saw beside the image (zeros: it sees the image alone)
  DirectionCue cue{};   // what the actor saw beside the image (zeros: no cue, or no previous step)
};

class RolloutBuffer {
 public:
  RolloutBuffer(int64_t capacity, int64_t env_count);

  int64_t size() const { return size_; }
  int64_t capacity() const { return capacity_; }
  bool full() const { return size_ == capacity_; }
  // Appends a completed step; links it after the env's previous step of the same
  // episode when that one did not end. Aborts when full (an invariant of the caller).
  void add(const Transition& t, const uint8_t* pixels, float reward, float distance_m, StepEnd end);
  // Value of the observation that followed the last stored step of env `env_index`
  // (for a step the buffer cut, or the estimate for a truncated one).
  void set_bootstrap(int64_t index, float next_value) { bootstrap_[index] = next_value; }
  // Index of the env's last stored step, or -1.
  int64_t last_of_env(uint32_t env_index) const { return last_of_env_[env_index]; }
  // Removes the steps of the env's episode that has not ended (an env lost mid-episode:
  // its steps would otherwise bootstrap from an observation that never comes). The other
  // steps keep their order and links. Returns how many were removed.
  int64_t drop_open_episode(uint32_t env_index);
  void clear();

  // Storage, [capacity] (pixels: [capacity][64*64*3]); valid up to size().
  const uint8_t* pixels() const { return pixels_.data(); }
  const float* actions() const { return actions_.data(); }  // [capacity][2]
  const float* means() const { return means_.data(); }      // [capacity][2]
  const float* states() const { return states_.data(); }    // [capacity][kCriticStateDims]
  const float* cues() const { return cues_.data(); }        // [capacity][kCueDims]
  const std::vector<float>& distances_m() const { return distances_m_; }
  const std::vector<float>& log_probs() const { return log_probs_; }
  const std::vector<float>& values() const { return values_; }
  const std::vector<float>& rewards() const { return rewards_; }
  const std::vector<StepEnd>& ends() const { return ends_; }
  const std::vector<int64_t>& next_in_episode() const { return next_; }
  const std::vector<float>& bootstrap() const { return bootstrap_; }
  const std::vector<uint32_t>& episodes() const { return episode_of_; }

 private:
  int64_t capacity_, size_ = 0;
  std::vector<uint8_t> pixels_;
  std::vector<float> actions_, means_, states_, cues_, log_probs_, values_, rewards_, distances_m_, bootstrap_;
  std::vector<StepEnd> ends_;
  std::vector<int64_t> next_, previous_;  // links within an env episode, -1 at its ends
  std::vector<int64_t> last_of_env_;
  std::vector<uint32_t> episode_of_;
};

}  // namespace vpf::trainer
