#pragma once
// What PPO learns and keeps: the actor (Table I, from an SL checkpoint), the critic
// (Table III, fresh unless the checkpoint holds one), one Adam per network (paper §5:
// separate actor and critic learning rates), the Eq. 1-2 scaling and the SL config
// (action frame, memory format) the actor was trained with.
//
// act(): one batched forward pass of both networks over the images waiting, then
// u = mean + N(0, sd_d) per component d, log_prob = gaussian_log_prob(u; mean, sd)
// (ppo_loss.h, the same function the update uses), metres = scaling^-1(clamp(u, -1, 1)).
// The critic sees the image, or with critic_input image+state also the path state (an
// asymmetric critic, ppo_config.h); `states` are then [n][kCriticStateDims], else ignored.
// An actor with a direction cue (SL's --direction-cue) also sees `cues` [n], else ignored.
// Values are in the critic's target units (reward x reward_scale): with value
// normalisation the network's output is de-normalised by the running return statistics.

#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <torch/optim/adam.h>

#include "trainer/learning/output_scaling.h"
#include "trainer/learning/ppo_config.h"
#include "trainer/learning/ppo_rollout.h"
#include "trainer/learning/return_normaliser.h"
#include "trainer/learning/sl_config.h"
#include "trainer/nets/actor_net.h"
#include "trainer/nets/critic_net.h"

namespace vpf::trainer {

struct ActBatch {
  std::vector<std::array<float, 2>> mean, action;  // normalised: tanh mean, unclipped u
  std::vector<std::array<double, 2>> action_m;     // what the env gets, metres
  std::vector<float> log_prob, value;
};

class PpoAgent {
 public:
  // Loads `file`: the actor (+ critic if held) and scaling/config; with
  // load_optimizers (resume) also both Adam states and the PPO config. Throws
  // InputError naming the file for a missing, corrupt or mismatched checkpoint.
  PpoAgent(const std::string& file, bool resume, const PpoConfig& config);

  using Sd = std::array<double, 2>;
  ActBatch act(const uint8_t* pixels, const DirectionCue* cues, const CriticState* states, int64_t n,
               const Sd& noise_sd, std::mt19937_64& rng);
  ActBatch act(const uint8_t* pixels, const DirectionCue* cues, const CriticState* states, int64_t n, double noise_sd,
               std::mt19937_64& rng) {
    return act(pixels, cues, states, n, Sd{noise_sd, noise_sd}, rng);
  }
  std::vector<float> values(const uint8_t* pixels, const CriticState* states, int64_t n);
  torch::Tensor input(const uint8_t* pixels, int64_t n) const;  // uint8 HWC -> network input
  // The critic's state input [n, kCriticStateDims], or an undefined tensor when it sees the image alone.
  torch::Tensor state_input(const float* states, int64_t n) const;
  // The actor's cue input [n, kCueDims], or an undefined tensor when it has none.
  torch::Tensor cue_input(const float* cues, int64_t n) const;
  // The critic's output for a batch of inputs, in target units (de-normalised).
  torch::Tensor value_of(const torch::Tensor& x, const torch::Tensor& state);
  // Exploration SD per normalised component: noise_sd, or noise_m metres through the
  // actor's Eq. 1-2 scaling (ppo_config.h).
  Sd exploration_sd(const PpoConfig& config) const;

  // A copy of the actor's parameters, and the L2 distance of the actor to such a copy.
  std::vector<torch::Tensor> actor_snapshot() const;
  double actor_distance_to(const std::vector<torch::Tensor>& snapshot) const;

  void set_learning_rates(double actor_lr, double critic_lr);
  // PPO checkpoint: epoch = PPO episodes done; config = the SL text + "# ppo." lines.
  void save(const std::string& file, int64_t episodes_done, const PpoConfig& config);
  // Sum of squared parameter differences against the actor in `file` (same network).
  double actor_distance_to(const std::string& file);

  Actor actor{nullptr};
  Critic critic{nullptr};
  std::unique_ptr<torch::optim::Adam> actor_optimizer, critic_optimizer;
  OutputScaling scaling;
  SlConfig sl_config;
  std::string sl_config_text;    // as the checkpoint had it, minus "# ppo." lines
  ReturnNormaliser value_stats;  // running return statistics (used when value_norm)
  bool value_norm = false;       // the critic's output is standardised (PpoConfig::value_norm)
  bool critic_loaded = false;    // false: a fresh critic (an SL checkpoint)
  int64_t episodes_done = 0;     // from a resumed checkpoint
  PpoConfig resumed_config;      // from a resumed checkpoint
};

}  // namespace vpf::trainer
