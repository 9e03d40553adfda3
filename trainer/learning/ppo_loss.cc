#include "trainer/learning/ppo_loss.h"

#include <cmath>

#include <torch/torch.h>

namespace vpf::trainer {

torch::Tensor gaussian_log_prob(const torch::Tensor& u, const torch::Tensor& mean, double sd) {
  const double log_norm = std::log(sd) + 0.5 * std::log(2.0 * M_PI);
  const torch::Tensor z = (u - mean) / sd;
  return (-0.5 * z * z - log_norm).sum(-1);
}

torch::Tensor gaussian_log_prob(const torch::Tensor& u, const torch::Tensor& mean, const std::array<double, 2>& sd) {
  const torch::Tensor sd_t = torch::tensor({sd[0], sd[1]}, u.options());
  const torch::Tensor z = (u - mean) / sd_t;
  return (-0.5 * z * z - sd_t.log() - 0.5 * std::log(2.0 * M_PI)).sum(-1);
}

PolicyLoss clipped_surrogate(const torch::Tensor& new_log_prob, const torch::Tensor& old_log_prob,
                             const torch::Tensor& advantages, double clip_eps) {
  PolicyLoss out;
  const torch::Tensor log_ratio = new_log_prob - old_log_prob;
  const torch::Tensor ratio = log_ratio.exp();
  // Policy loss (Eq. 8): the pessimistic bound of the unclipped and clipped objectives.
  const torch::Tensor unclipped = -advantages * ratio;
  const torch::Tensor clipped = -advantages * torch::clamp(ratio, 1.0 - clip_eps, 1.0 + clip_eps);
  out.loss = torch::max(unclipped, clipped).mean();
  {
    torch::NoGradGuard no_grad;
    out.approx_kl = ((ratio - 1) - log_ratio).mean().item<double>();
    out.clipfrac = ((ratio - 1.0).abs() > clip_eps).to(torch::kFloat64).mean().item<double>();
  }
  return out;
}

torch::Tensor value_loss(const torch::Tensor& new_value, const torch::Tensor& old_value, const torch::Tensor& returns,
                         bool clip, double clip_eps) {
  const torch::Tensor unclipped = (new_value - returns).pow(2);
  if (!clip) return 0.5 * unclipped.mean();
  const torch::Tensor clipped_value = old_value + torch::clamp(new_value - old_value, -clip_eps, clip_eps);
  return 0.5 * torch::max(unclipped, (clipped_value - returns).pow(2)).mean();
}

torch::Tensor normalise(const torch::Tensor& a) {
  if (a.numel() < 2) return a - a.mean();
  return (a - a.mean()) / (a.std() + 1e-8);
}

}  // namespace vpf::trainer
