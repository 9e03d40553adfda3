#pragma once
// Generalised advantage estimation (Schulman et al. 2016) over a rollout buffer whose
// steps come from several env episodes interleaved [ours: paper §5 gives no estimator].
// Per step t (V = the critic's value at acting time):
//   V_next = V[next_in_episode[t]] when the episode continues inside the buffer,
//            bootstrap[t]          when the buffer cut the episode after t, or t was
//                                  truncated by the step limit (an estimate of V(s_{t+1})),
//            0                     when t is terminal (path complete / off track).
//   delta_t = r_t + gamma V_next - V[t]
//   A_t     = delta_t + gamma lambda A[next_in_episode[t]]  (only while the episode continues
//                                                            inside the buffer, else A_t = delta_t)
//   return_t = A_t + V[t]   (the critic's target; lambda = 1 gives the discounted return
//                            sum_i gamma^(i-t) r_i of paper §5 plus the bootstrap tail)
// Pure, torch-free; next_in_episode[t] > t always (steps are stored in time order).

#include <cstdint>
#include <vector>

#include "trainer/learning/ppo_rollout.h"

namespace vpf::trainer {

struct GaeResult {
  std::vector<float> advantages, returns;
};

GaeResult compute_gae(const std::vector<float>& rewards, const std::vector<float>& values,
                      const std::vector<StepEnd>& ends, const std::vector<int64_t>& next_in_episode,
                      const std::vector<float>& bootstrap, int64_t size, double gamma, double lambda);

// With reward_scale != 1 the rewards are multiplied by it first [ours, PpoConfig::reward_scale];
// the buffer's values then are (and the critic learns) returns in the same scaled units.
inline GaeResult compute_gae(const RolloutBuffer& b, double gamma, double lambda, double reward_scale = 1.0) {
  if (reward_scale == 1.0)
    return compute_gae(b.rewards(), b.values(), b.ends(), b.next_in_episode(), b.bootstrap(), b.size(), gamma, lambda);
  std::vector<float> rewards(b.rewards());
  for (float& r : rewards) r = static_cast<float>(r * reward_scale);
  return compute_gae(rewards, b.values(), b.ends(), b.next_in_episode(), b.bootstrap(), b.size(), gamma, lambda);
}

// 1 - Var(returns - values) / Var(returns): 1 = the critic explains the returns, <= 0 = no
// better than a constant (CleanRL's explained_variance). NaN when the returns never vary.
double explained_variance(const std::vector<float>& values, const std::vector<float>& returns, int64_t size);

}  // namespace vpf::trainer
