// A tiny supervised run on images rendered by the real simulation (SimWorld in
// process, expert labels in the camera frame) lowers the test loss, and the epoch
// statistics are consistent (metres = normalised error x the Eq. 1-2 scale).
// The DDS path to the same data is tested in tests/integration/train_sl_dds_test.cc.
#include <gtest/gtest.h>

#include <ATen/Parallel.h>
#include <torch/torch.h>

#include "pipeline/errors.h"
#include "sim_publisher/env/sim_world.h"
#include "tests/unit/native_bf16.h"
#include "trainer/learning/sl_training.h"

namespace vpf::trainer {
namespace {

// Every `stride`-th step of one expert episode over the built-in training path.
SlDataset render_expert_images(int stride, int max_images) {
  sim::SimConfig config;  // defaults: irb4600, heading follow, camera-frame actions
  sim::SimWorld world(config);
  world.begin_episode("train", +1, 1);
  std::vector<uint8_t> pixels;
  std::vector<double> labels;
  std::vector<uint8_t> frame(64 * 64 * 3);
  for (int step = 0; !world.expert_done() && static_cast<int>(labels.size() / 2) < max_images; ++step) {
    const Eigen::Vector2d action = world.expert_step(true);
    if (step % stride == 0) {
      world.observe(frame.data());
      pixels.insert(pixels.end(), frame.begin(), frame.end());
      labels.insert(labels.end(), {action.x(), action.y()});
    }
    world.apply(action, true, 0.0);
  }
  const int64_t n = static_cast<int64_t>(labels.size() / 2);
  return {torch::from_blob(pixels.data(), {n, 64, 64, 3}, torch::kUInt8).clone(),
          torch::from_blob(labels.data(), {n, 2}, torch::kFloat64).clone(), torch::Tensor()};
}

TEST(TrainerSupervised, TinyRunOnSimulatedImagesLowersTheTestLoss) {
  at::set_num_threads(2);
  const SlDataset all = render_expert_images(3, 120);
  ASSERT_EQ(all.size(), 120);
  const auto [train, test] = split_dataset(all, 0.1, 1);
  EXPECT_EQ(test.size(), 12);
  EXPECT_EQ(train.size(), 108);

  SlConfig config;
  config.epochs = 3;
  SlState state(config, fit_output_scaling(train));
  const SlData data(train, test, state.scaling);
  const auto [loss_before, mae_before_m] = evaluate_sl(state, data.test, data.test_targets);

  std::vector<SlEpochStats> epochs;
  train_supervised(state, data, {[&](const SlEpochStats& s, SlState&) { epochs.push_back(s); }, {}});
  ASSERT_EQ(epochs.size(), 3u);
  EXPECT_EQ(state.epochs_done, 3);
  for (size_t e = 0; e < epochs.size(); ++e) {
    EXPECT_EQ(epochs[e].epoch, static_cast<int64_t>(e));
    EXPECT_DOUBLE_EQ(epochs[e].learning_rate, 1e-4);  // paper §4: e < 100
    EXPECT_EQ(epochs[e].train_samples, 108);
    EXPECT_TRUE(std::isfinite(epochs[e].train_loss));
  }
  const double loss_after = epochs.back().test_loss;
  std::printf("test loss before %.4f, after 3 epochs %.4f\n", loss_before, loss_after);
  EXPECT_LT(loss_after, 0.8 * loss_before) << "before " << loss_before << ", after " << loss_after;
  EXPECT_LT(epochs.back().test_mae_m, mae_before_m);
  // Millimetre-sized steps: the error in metres is the normalised error times the scale.
  const double scale_m = 0.5 * (state.scaling.metres_per_unit(0) + state.scaling.metres_per_unit(1));
  EXPECT_GT(epochs.back().test_mae_m, 0.0);
  EXPECT_LT(epochs.back().test_mae_m, 2.0 * scale_m * loss_after + 1e-9);
}

// --precision bf16: the same run under CPU autocast learns too, the weights stay fp32, and
// the checkpoint text says how it was trained.
TEST(TrainerSupervised, Bf16TrainingLowersTheTestLossAndKeepsFp32Weights) {
  VPF_SKIP_UNLESS_NATIVE_BF16();
  at::set_num_threads(2);
  const SlDataset all = render_expert_images(3, 120);
  const auto [train, test] = split_dataset(all, 0.1, 1);
  SlConfig config;
  config.epochs = 3;
  config.precision = "bf16";
  SlState state(config, fit_output_scaling(train));
  const SlData data(train, test, state.scaling);
  const double loss_before = evaluate_sl(state, data.test, data.test_targets).first;
  double loss_after = 0;
  train_supervised(state, data, {[&](const SlEpochStats& s, SlState&) { loss_after = s.test_loss; }, {}});
  EXPECT_LT(loss_after, 0.8 * loss_before) << "before " << loss_before << ", after " << loss_after;
  for (const torch::Tensor& p : state.actor->parameters()) EXPECT_EQ(p.scalar_type(), torch::kFloat32);
  EXPECT_NE(to_text(state.config).find("precision = bf16\n"), std::string::npos);
  EXPECT_EQ(sl_config_from_text(to_text(state.config), "t").precision, "bf16");
}

// Whatever the CPU: a checkpoint's text names its precision, older ones mean fp32.
TEST(TrainerSupervised, TheCheckpointTextNamesThePrecision) {
  SlConfig config;
  config.precision = "bf16";
  EXPECT_EQ(sl_config_from_text(to_text(config), "t").precision, "bf16");
  EXPECT_EQ(sl_config_from_text("epochs = 3\n", "old").precision, "fp32");  // older checkpoints
  EXPECT_THROW(sl_config_from_text("precision = fp16\n", "bad"), InputError);
}

}  // namespace
}  // namespace vpf::trainer
