#pragma once
// The loss terms of PPO (Schulman et al. 2017; paper §5, Eq. 8) as plain tensor
// functions, so unit tests check them on hand-made batches.

#include <array>

#include <torch/types.h>

namespace vpf::trainer {

// log N(u; mean, sd^2 I), summed over the action components: [N, D] -> [N].
// The density of the *unclipped* normalised action u (see ppo_config.h).
torch::Tensor gaussian_log_prob(const torch::Tensor& u, const torch::Tensor& mean, double sd);
// The same with one SD per component (D = 2): log N(u; mean, diag(sd_d^2)).
torch::Tensor gaussian_log_prob(const torch::Tensor& u, const torch::Tensor& mean, const std::array<double, 2>& sd);

struct PolicyLoss {
  torch::Tensor loss;    // scalar, to minimise: -mean(min(r A, clip(r, 1-eps, 1+eps) A))
  double approx_kl = 0;  // mean((r - 1) - log r): the low-variance KL(old || new) estimator
  double clipfrac = 0;   // share of samples with |r - 1| > eps
};

// new_log_prob carries the gradient; old_log_prob and advantages are constants.
PolicyLoss clipped_surrogate(const torch::Tensor& new_log_prob, const torch::Tensor& old_log_prob,
                             const torch::Tensor& advantages, double clip_eps);

// 0.5 mean((V - R)^2); with clip, 0.5 mean(max((V - R)^2, (V_old + clip(V - V_old, +-eps) - R)^2)).
torch::Tensor value_loss(const torch::Tensor& new_value, const torch::Tensor& old_value, const torch::Tensor& returns,
                         bool clip, double clip_eps);

// (a - mean(a)) / (std(a) + 1e-8): CleanRL's per-minibatch advantage normalisation.
torch::Tensor normalise(const torch::Tensor& advantages);

}  // namespace vpf::trainer
