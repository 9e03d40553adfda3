#include "trainer/learning/ppo_update.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include <torch/torch.h>

#include "trainer/learning/ppo_gae.h"
#include "trainer/learning/ppo_loss.h"
#include "trainer/nets/precision.h"

namespace vpf::trainer {
namespace {

constexpr int64_t kEvalBatch = 256;  // no-grad critic passes over the whole buffer

torch::Tensor tensor_of(const float* p, std::vector<int64_t> shape) {
  return torch::from_blob(const_cast<float*>(p), shape, torch::kFloat32).clone();
}

// Rows of a batch input; an absent input (the image-only critic's state) stays absent.
torch::Tensor rows(const torch::Tensor& t, const torch::Tensor& index) {
  return t.defined() ? t.index_select(0, index) : t;
}
torch::Tensor rows(const torch::Tensor& t, int64_t from, int64_t to) { return t.defined() ? t.slice(0, from, to) : t; }

// A minibatch of images in the layout the rollout gave them (channels-last when the actor is).
// index_select returns NCHW, and on libtorch's generic bf16 kernels (a CPU without native
// bf16) the two layouts round differently: the update then saw ratios of a policy that had
// not moved (clipfrac 0.34, approx-KL 0.014 at learning rate 0; trainer_ppo_loss_test.cc).
torch::Tensor image_rows(const torch::Tensor& images, const torch::Tensor& index) {
  return images.index_select(0, index).contiguous(images.suggest_memory_format());
}

// The critic's (de-normalised) values of every input, without gradients.
std::vector<float> critic_values(PpoAgent& agent, const torch::Tensor& images, const torch::Tensor& states) {
  torch::NoGradGuard no_grad;
  std::vector<float> out;
  for (int64_t from = 0; from < images.size(0); from += kEvalBatch) {
    const int64_t to = std::min(images.size(0), from + kEvalBatch);
    const torch::Tensor v =
        agent.value_of(images.slice(0, from, to), rows(states, from, to)).to(torch::kFloat32).contiguous();
    out.insert(out.end(), v.data_ptr<float>(), v.data_ptr<float>() + v.numel());
  }
  return out;
}

// 0.5 E[(V - R)^2] in the units the critic learns in (standardised with ValueNorm).
double critic_loss(const PpoAgent& agent, const std::vector<float>& values, const std::vector<float>& returns) {
  const double scale = agent.value_norm ? agent.value_stats.sd() : 1.0;
  double sum = 0;
  for (size_t i = 0; i < returns.size(); ++i) {
    const double d = (values[i] - returns[i]) / scale;
    sum += d * d;
  }
  return returns.empty() ? 0 : 0.5 * sum / static_cast<double>(returns.size());
}

// The training passes, in `precision`; their outputs in fp32 for the losses.
torch::Tensor actor_mean(PpoAgent& agent, const torch::Tensor& images, const torch::Tensor& cues, Precision precision) {
  const AutocastScope autocast(precision);
  return agent.actor->forward(images, cues).to(torch::kFloat32);
}

torch::Tensor critic_output(PpoAgent& agent, const torch::Tensor& images, const torch::Tensor& states,
                            Precision precision) {
  const AutocastScope autocast(precision);
  return agent.critic->forward(images, states).reshape({images.size(0)}).to(torch::kFloat32);
}

// The behaviour policy's log-probs recomputed in the update's precision: the rollout's fp32
// values differ from bf16 passes by rounding alone, which would otherwise enter the ratio as
// if the policy had moved (measured at sigma 0.02, |mu| ~ 0.8: approx-KL 3.3e-3 and 3 % of the
// samples clipped before any step; recomputed, 2.6e-4 and none; trainer_ppo_loss_test.cc).
// Passes of `batch` rows in the images' layout, as the update's own minibatches: the same
// kernels and shapes, so the rounding is the same as theirs.
torch::Tensor log_probs_at(PpoAgent& agent, const torch::Tensor& images, const torch::Tensor& cues,
                           const torch::Tensor& actions, const PpoAgent::Sd& sd, Precision precision, int64_t batch) {
  torch::NoGradGuard no_grad;
  agent.actor->eval();
  std::vector<torch::Tensor> parts;
  for (int64_t from = 0; from < images.size(0); from += batch) {
    const int64_t to = std::min(images.size(0), from + batch);
    const torch::Tensor mean = actor_mean(agent, images.slice(0, from, to), rows(cues, from, to), precision);
    parts.push_back(gaussian_log_prob(actions.slice(0, from, to), mean, sd));
  }
  return torch::cat(parts).to(torch::kFloat32).contiguous();
}

void shuffle_into(std::vector<int64_t>& order, std::mt19937_64& rng) {
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
}

}  // namespace

PpoUpdateStats ppo_update(PpoAgent& agent, const RolloutBuffer& buffer, const PpoConfig& c, std::mt19937_64& rng,
                          bool train_actor) {
  const auto start = std::chrono::steady_clock::now();
  const int64_t n = buffer.size();
  PpoUpdateStats s;
  s.transitions = n;
  if (n == 0) return s;
  const PpoAgent::Sd sd = agent.exploration_sd(c);

  // 1. GAE and returns, with the values acting saw (see ppo_gae.h for done vs truncated).
  const GaeResult gae = compute_gae(buffer, c.gamma, c.gae_lambda, c.reward_scale);
  // Logged in reward units, whatever scale the critic works in.
  s.mean_advantage = std::accumulate(gae.advantages.begin(), gae.advantages.end(), 0.0) / n / c.reward_scale;
  s.mean_return = std::accumulate(gae.returns.begin(), gae.returns.end(), 0.0) / n / c.reward_scale;

  // 2. Value targets: the running statistics see this buffer's returns first.
  if (agent.value_norm) agent.value_stats.update(gae.returns.data(), n);
  std::vector<float> targets(gae.returns);
  if (agent.value_norm)
    for (float& t : targets) t = static_cast<float>(agent.value_stats.normalise(t));

  // The whole batch as tensors, once (1024 images = 50 MB of float input).
  const torch::Tensor images = agent.input(buffer.pixels(), n);
  const torch::Tensor states = agent.state_input(buffer.states(), n);  // undefined: the critic sees images only
  const torch::Tensor cues = agent.cue_input(buffer.cues(), n);        // undefined: the actor sees images only
  const torch::Tensor actions = tensor_of(buffer.actions(), {n, kActionDims});
  const Precision precision = parse_precision(c.precision, "precision");
  const torch::Tensor old_log_prob = precision == Precision::fp32
                                         ? tensor_of(buffer.log_probs().data(), {n})
                                         : log_probs_at(agent, images, cues, actions, sd, precision, c.minibatch_size);
  const torch::Tensor advantages = tensor_of(gae.advantages.data(), {n});
  const torch::Tensor target_t = tensor_of(targets.data(), {n});
  torch::Tensor old_value = tensor_of(buffer.values().data(), {n});
  if (agent.value_norm) old_value = (old_value - agent.value_stats.mean()) / agent.value_stats.sd();

  // 3. Diagnostics before the update.
  s.explained_variance = explained_variance(buffer.values(), gae.returns, n);
  s.critic_loss_before = critic_loss(agent, critic_values(agent, images, states), gae.returns);
  s.buffer = buffer_diagnostics(buffer, gae.advantages, sd, c.reward_scale);
  const std::vector<torch::Tensor> actor_before = agent.actor_snapshot();

  agent.actor->train();
  agent.critic->train();
  const double max_norm = c.max_grad_norm > 0 ? c.max_grad_norm : INFINITY;  // 0: no clipping
  std::vector<int64_t> order(n);
  const auto minibatch = [&](int64_t from) {
    return torch::from_blob(order.data() + from, {std::min(c.minibatch_size, n - from)}, torch::kLong);
  };

  // 4. Actor: clipped surrogate on the log-prob of the stored unclipped u.
  int64_t actor_batches = 0;
  for (int64_t epoch = 0; train_actor && epoch < c.update_epochs; ++epoch) {
    shuffle_into(order, rng);
    double epoch_kl = 0;
    int64_t epoch_batches = 0;
    for (int64_t from = 0; from < n; from += c.minibatch_size) {
      const torch::Tensor idx = minibatch(from);
      torch::Tensor adv = advantages.index_select(0, idx);
      if (c.normalise_advantages) adv = normalise(adv);
      const torch::Tensor mean = actor_mean(agent, image_rows(images, idx), rows(cues, idx), precision);
      const torch::Tensor new_log_prob = gaussian_log_prob(actions.index_select(0, idx), mean, sd);
      const PolicyLoss pl = clipped_surrogate(new_log_prob, old_log_prob.index_select(0, idx), adv, c.clip_eps);
      agent.actor_optimizer->zero_grad();
      pl.loss.backward();
      s.actor_grad_norm += torch::nn::utils::clip_grad_norm_(agent.actor->parameters(), max_norm);
      agent.actor_optimizer->step();
      s.policy_loss += pl.loss.item<double>();
      s.approx_kl += pl.approx_kl;
      s.clipfrac += pl.clipfrac;
      epoch_kl += pl.approx_kl;
      ++epoch_batches;
      ++actor_batches;
    }
    s.epochs_run = epoch + 1;
    // Early stop [ours, optional]: the policy moved farther than target_kl this epoch.
    if (c.target_kl > 0 && epoch_kl / epoch_batches > c.target_kl) break;
  }
  s.actor_trained = actor_batches > 0;

  // 5. Critic: MSE to the (standardised) returns, optionally clipped; its own Adam.
  int64_t critic_batches = 0;
  for (int64_t epoch = 0; epoch < c.critic_epochs; ++epoch) {
    shuffle_into(order, rng);
    for (int64_t from = 0; from < n; from += c.minibatch_size) {
      const torch::Tensor idx = minibatch(from);
      const torch::Tensor new_value = critic_output(agent, image_rows(images, idx), rows(states, idx), precision);
      const torch::Tensor vl = value_loss(new_value, old_value.index_select(0, idx), target_t.index_select(0, idx),
                                          c.clip_value_loss, c.clip_eps);
      agent.critic_optimizer->zero_grad();
      vl.backward();
      s.critic_grad_norm += torch::nn::utils::clip_grad_norm_(agent.critic->parameters(), max_norm);
      agent.critic_optimizer->step();
      s.value_loss += vl.item<double>();
      ++critic_batches;
    }
  }
  agent.actor->eval();
  agent.critic->eval();

  // 6. Diagnostics after the update.
  const std::vector<float> values_after = critic_values(agent, images, states);
  s.critic_loss_after = critic_loss(agent, values_after, gae.returns);
  s.explained_variance_after = explained_variance(values_after, gae.returns, n);
  s.actor_step_l2 = agent.actor_distance_to(actor_before);
  s.minibatches = actor_batches + critic_batches;
  if (actor_batches) {
    s.policy_loss /= actor_batches;
    s.approx_kl /= actor_batches;
    s.clipfrac /= actor_batches;
    s.actor_grad_norm /= actor_batches;
  }
  if (critic_batches) {
    s.value_loss /= critic_batches;
    s.critic_grad_norm /= critic_batches;
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace vpf::trainer
