#pragma once
// Why PPO does or does not learn, measured on one rollout buffer (logged per update in
// ppo_log.csv and plotted in ppo_diagnostics.png; README "Reading PPO's diagnostics"):
//   off_best_share        share of steps at distance >= 10 mm, i.e. whose Eq. 9 reward is
//                         not the best band's. Near 0: every step earns the same reward,
//                         the return says nothing about the actions.
//   advantage_sd          spread of the raw GAE advantages, reward units (before the
//                         per-minibatch normalisation that makes every spread look alike).
//   advantage_noise_corr  Pearson correlation of the advantage with the exploration noise
//                         z_d = (u_d - mu_d) / sigma_d, per action component d. The policy
//                         gradient of a Gaussian is E[A z / sigma]: with |corr| ~ 1/sqrt(N)
//                         (N = buffer size) it is noise, and the actor random-walks.
// Torch-free, pure.

#include <array>
#include <cstdint>
#include <vector>

#include "trainer/learning/ppo_rollout.h"

namespace vpf::trainer {

struct BufferDiagnostics {
  double off_best_share = 0;
  double advantage_sd = 0;
  std::array<double, kActionDims> advantage_noise_corr{};
};

// advantages: GAE in the critic's units (reward x reward_scale), divided back here.
BufferDiagnostics buffer_diagnostics(const RolloutBuffer& buffer, const std::vector<float>& advantages,
                                     const std::array<double, kActionDims>& noise_sd, double reward_scale);

// Pearson correlation of a and b (first n); 0 when either does not vary.
double pearson_correlation(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace vpf::trainer
