#pragma once
// One PPO update (paper §5) over a full (or, at the very end, partial) rollout buffer:
// bootstrap values must already be in the buffer. Reads top to bottom like CleanRL's
// ppo_continuous_action.py, with the actor and the critic in loops of their own (they are
// separate networks with separate optimisers, paper §5, so nothing is lost):
//   1. GAE on the values acting saw
//   2. value targets: the running return statistics take this buffer (ValueNorm)
//   3. diagnostics before: critic loss, explained variance, reward / advantage / noise
//   4. actor: K epochs of shuffled minibatches of the clipped surrogate (not in warm-up)
//   5. critic: K_c epochs of the value loss on the (standardised) returns
//   6. diagnostics after: critic loss, explained variance, how far the actor moved

#include <array>
#include <cstdint>
#include <random>

#include "trainer/learning/ppo_agent.h"
#include "trainer/learning/ppo_config.h"
#include "trainer/learning/ppo_diagnostics.h"
#include "trainer/learning/ppo_rollout.h"

namespace vpf::trainer {

struct PpoUpdateStats {
  int64_t transitions = 0, epochs_run = 0, minibatches = 0;
  bool actor_trained = false;                            // false in the critic's warm-up
  double policy_loss = 0, value_loss = 0;                // means over every minibatch
  double approx_kl = 0, clipfrac = 0;                    // means over the actor's minibatches (CleanRL's names)
  double explained_variance = 0;                         // of the values acted with vs the GAE returns
  double explained_variance_after = 0;                   // of the updated critic vs the same returns
  double critic_loss_before = 0, critic_loss_after = 0;  // 0.5 E[(V - R)^2], critic's units
  double mean_advantage = 0, mean_return = 0;
  double actor_grad_norm = 0, critic_grad_norm = 0;  // before clipping, mean over minibatches
  double actor_step_l2 = 0;                          // L2 norm of this update's change of the actor's weights
  BufferDiagnostics buffer;                          // off-best share, advantage spread, corr(A, z)
  double seconds = 0;
};

// train_actor false: the critic's warm-up (the actor is not changed).
PpoUpdateStats ppo_update(PpoAgent& agent, const RolloutBuffer& buffer, const PpoConfig& config, std::mt19937_64& rng,
                          bool train_actor = true);

}  // namespace vpf::trainer
