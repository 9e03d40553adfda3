#pragma once
// The reward PPO learns from, chosen by `vpf train ppo --reward`:
//   eq9     the env's reward as published (paper §5, Eq. 9: +10 below 10 mm, +5 below
//           20 mm, -1 below 50 mm, -2 below 100 mm, else -5);
//   graded  [ours] below 10 mm: 10 - 5 d / (10 mm), falling from 10 on the path to 5 at
//           10 mm, where it meets Eq. 9's next band; the env's Eq. 9 reward beyond.
// Eq. 9 is flat below 10 mm: a policy that stays within it earns +10 whatever it does,
// so PPO sees no reason to be more accurate (README "Reading PPO's diagnostics"); graded
// keeps paying for accuracy there. Computed by the learner from the env's distance
// (Eq. 10), so the same envs (the sim, the robot gateway) serve both. Torch-free.

#include <string>

namespace vpf::trainer {

enum class RewardKind { eq9, graded };

// "eq9" or "graded"; throws UsageError otherwise.
RewardKind reward_kind_from(const std::string& name);

// The learner's reward for a step whose env reward is env_reward at distance_m.
double learner_reward(RewardKind kind, double env_reward, double distance_m);

}  // namespace vpf::trainer
