#include "trainer/learning/sl_training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include <torch/nn/functional/loss.h>

#include "trainer/data/direction_cue.h"
#include "trainer/learning/lr_schedule.h"
#include "trainer/nets/image_input.h"
#include "trainer/nets/precision.h"

namespace vpf::trainer {
namespace {

// Mean |error| per component [2] -> metres, averaged over dx and dy.
double to_metres(const OutputScaling& scaling, const torch::Tensor& mean_abs_per_dim) {
  const torch::Tensor m = mean_abs_per_dim.to(torch::kFloat64).contiguous();
  return 0.5 *
         (scaling.metres_per_unit(0) * m.data_ptr<double>()[0] + scaling.metres_per_unit(1) * m.data_ptr<double>()[1]);
}

void set_learning_rate(torch::optim::Optimizer& optimizer, double lr) {
  for (auto& group : optimizer.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
}

// Each cue turned by U(-jitter, jitter) degrees (direction_cue.h: rotated); zero cues stay zero.
torch::Tensor jittered_cues(const torch::Tensor& cues, double jitter_deg, std::mt19937_64& rng) {
  const torch::Tensor in = cues.contiguous();
  torch::Tensor out = torch::empty_like(in);
  const double jitter_rad = jitter_deg * M_PI / 180.0;
  std::uniform_real_distribution<double> angle(-jitter_rad, jitter_rad);
  const auto* from = reinterpret_cast<const DirectionCue*>(in.data_ptr<float>());
  auto* to = reinterpret_cast<DirectionCue*>(out.data_ptr<float>());
  for (int64_t i = 0; i < in.size(0); ++i) to[i] = rotated(from[i], angle(rng));
  return out;
}

}  // namespace

SlData::SlData(const SlDataset& tr, const SlDataset& te, const OutputScaling& scaling)
    : train(tr),
      test(te),
      train_targets(normalise_labels(tr.labels_m, scaling)),
      test_targets(normalise_labels(te.labels_m, scaling)) {}

SlEpochStats run_sl_epoch(SlState& state, const SlData& data) {
  const auto start = std::chrono::steady_clock::now();
  const SlConfig& c = state.config;
  SlEpochStats stats;
  stats.epoch = state.epochs_done;
  stats.learning_rate = sl_learning_rate(stats.epoch);
  set_learning_rate(*state.optimizer, stats.learning_rate);

  // This epoch's randomness from (seed, epoch) alone: resumable exactly.
  std::mt19937_64 rng(c.seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(stats.epoch) + 1);
  const int64_t n = data.train.size();
  std::vector<int64_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  std::uniform_real_distribution<float> gain(static_cast<float>(1 - c.brightness),
                                             static_cast<float>(1 + c.brightness));
  std::vector<float> gains(n);
  for (float& g : gains) g = gain(rng);
  // Drawn only when the actor takes a cue, so runs without one keep their random stream.
  const bool with_cue = state.actor->cue_dims() > 0;
  const torch::Tensor train_cues = with_cue ? jittered_cues(data.train.cues, c.cue_jitter_deg, rng) : torch::Tensor();

  state.actor->train();
  const Precision precision = parse_precision(c.precision, "precision");
  torch::Tensor abs_error_sum = torch::zeros({2}, torch::kFloat64);
  double loss_sum = 0;
  for (int64_t from = 0; from < n; from += c.batch_size) {
    const int64_t b = std::min(c.batch_size, n - from);
    const torch::Tensor idx = torch::from_blob(order.data() + from, {b}, torch::kLong);
    const torch::Tensor factor = torch::from_blob(gains.data() + from, {b, 1, 1, 1}, torch::kFloat32);
    // paper §4: random brightness of the input image by up to +-10 %, kept in [0, 1].
    const torch::Tensor x =
        images_to_input(data.train.images.index_select(0, idx), c.channels_last).mul_(factor).clamp_(0, 1);
    const torch::Tensor y = data.train_targets.index_select(0, idx);
    const torch::Tensor cue = with_cue ? train_cues.index_select(0, idx) : torch::Tensor();
    torch::Tensor out;
    {
      const AutocastScope autocast(precision);
      out = state.actor->forward(x, cue);
    }
    out = out.to(torch::kFloat32);                                      // the loss in fp32 whatever the passes ran in
    const torch::Tensor loss = torch::nn::functional::l1_loss(out, y);  // paper §4: mean absolute error
    state.optimizer->zero_grad();
    loss.backward();
    state.optimizer->step();
    loss_sum += loss.item<double>() * b;
    abs_error_sum += (out.detach() - y).abs().sum(0).to(torch::kFloat64);
  }
  stats.train_samples = n;
  stats.train_loss = n ? loss_sum / n : 0;
  stats.train_mae_m = n ? to_metres(state.scaling, abs_error_sum / n) : 0;
  std::tie(stats.test_loss, stats.test_mae_m) = evaluate_sl(state, data.test, data.test_targets);
  state.epochs_done += 1;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

std::pair<double, double> evaluate_sl(SlState& state, const SlDataset& set, const torch::Tensor& targets) {
  torch::NoGradGuard no_grad;
  state.actor->eval();
  const int64_t n = set.size();
  if (n == 0) return {0, 0};
  torch::Tensor abs_error_sum = torch::zeros({2}, torch::kFloat64);
  for (int64_t from = 0; from < n; from += state.config.eval_batch_size) {
    const int64_t b = std::min(state.config.eval_batch_size, n - from);
    const torch::Tensor x = images_to_input(set.images.narrow(0, from, b), state.config.channels_last);
    const torch::Tensor cue = state.actor->cue_dims() > 0 ? set.cues.narrow(0, from, b) : torch::Tensor();
    const torch::Tensor out = state.actor->forward(x, cue);
    abs_error_sum += (out - targets.narrow(0, from, b)).abs().sum(0).to(torch::kFloat64);
  }
  state.actor->train();
  const torch::Tensor mean_abs = abs_error_sum / n;
  return {mean_abs.mean().item<double>(), to_metres(state.scaling, mean_abs)};
}

void train_supervised(SlState& state, const SlData& data, const SlHooks& hooks) {
  while (state.epochs_done < state.config.epochs) {
    if (hooks.should_stop && hooks.should_stop()) return;
    const SlEpochStats stats = run_sl_epoch(state, data);
    if (hooks.on_epoch) hooks.on_epoch(stats, state);
  }
}

}  // namespace vpf::trainer
