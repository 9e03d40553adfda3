// The pieces that say why PPO learns or not, and the critic's and the reward's options:
// each checked against values computed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <torch/torch.h>

#include "pipeline/cli_args.h"
#include "pipeline/errors.h"
#include "trainer/data/expert_samples.h"
#include "trainer/learning/ppo_config.h"
#include "trainer/learning/ppo_diagnostics.h"
#include "trainer/learning/ppo_loss.h"
#include "trainer/learning/return_normaliser.h"
#include "trainer/learning/reward_shaping.h"
#include "trainer/learning/sl_config.h"

namespace vpf::trainer {
namespace {

TEST(ReturnNormaliser, MergesBatchesExactlyAndRoundTripsAsText) {
  ReturnNormaliser whole, parts;
  EXPECT_EQ(whole.mean(), 0.0);  // identity before any batch
  EXPECT_EQ(whole.sd(), 1.0);
  const std::vector<float> all = {1, 2, 3, 4}, first = {1, 2}, second = {3, 4};
  whole.update(all.data(), 4);
  parts.update(first.data(), 2);
  parts.update(second.data(), 2);
  // mean 2.5, population variance (2.25 + 0.25 + 0.25 + 2.25) / 4 = 1.25.
  EXPECT_DOUBLE_EQ(whole.mean(), 2.5);
  EXPECT_NEAR(whole.sd(), std::sqrt(1.25), 1e-12);
  EXPECT_NEAR(parts.mean(), 2.5, 1e-12);
  EXPECT_NEAR(parts.sd(), std::sqrt(1.25), 1e-12);
  EXPECT_NEAR(whole.normalise(4), 1.5 / std::sqrt(1.25), 1e-12);
  EXPECT_NEAR(whole.denormalise(whole.normalise(-7.0)), -7.0, 1e-12);

  ReturnNormaliser back;
  back.from_text("key = 1\n" + whole.to_text(), "t");
  EXPECT_EQ(back.count(), 4);
  EXPECT_DOUBLE_EQ(back.mean(), whole.mean());
  EXPECT_DOUBLE_EQ(back.sd(), whole.sd());
  EXPECT_THROW(back.from_text("# ppo_state.return_mean = x\n", "t"), InputError);
  // Equal returns: sd floored, the targets stay finite.
  ReturnNormaliser flat;
  const std::vector<float> same = {170, 170, 170};
  flat.update(same.data(), 3);
  EXPECT_EQ(flat.sd(), ReturnNormaliser::kMinSd);
}

TEST(RewardShaping, GradedPaysBelowTenMillimetresAndMeetsEquationNineThere) {
  EXPECT_EQ(learner_reward(RewardKind::eq9, 10, 0.004), 10.0);  // eq9: the env's reward
  EXPECT_DOUBLE_EQ(learner_reward(RewardKind::graded, 10, 0.0), 10.0);
  EXPECT_DOUBLE_EQ(learner_reward(RewardKind::graded, 10, 0.005), 7.5);
  EXPECT_NEAR(learner_reward(RewardKind::graded, 10, 0.0099), 5.05, 1e-12);
  EXPECT_EQ(learner_reward(RewardKind::graded, 5, 0.01), 5.0);  // Eq. 9's +5 band from 10 mm
  EXPECT_EQ(learner_reward(RewardKind::graded, -5, 0.3), -5.0);
  EXPECT_THROW(reward_kind_from("linear"), UsageError);
}

TEST(PpoDiagnostics, OffBandShareAdvantageSpreadAndNoiseCorrelation) {
  EXPECT_NEAR(pearson_correlation({1, 2, 3}, {2, 4, 6}), 1.0, 1e-12);
  EXPECT_NEAR(pearson_correlation({1, 2, 3}, {3, 2, 1}), -1.0, 1e-12);
  EXPECT_EQ(pearson_correlation({1, 2, 3}, {5, 5, 5}), 0.0);

  RolloutBuffer b(4, 1);
  const std::vector<uint8_t> pixels(kImageBytes, 0);
  const std::array<double, 2> sd = {0.1, 0.2};
  const float distances_m[4] = {0.005f, 0.012f, 0.0f, 0.05f};
  const float zx[4] = {1, -1, 1, -1}, zy[4] = {1, 1, -1, -1};
  for (int i = 0; i < 4; ++i) {
    Transition t;
    t.step = i;
    t.mean = {0.3f, -0.2f};
    t.action = {static_cast<float>(0.3 + sd[0] * zx[i]), static_cast<float>(-0.2 + sd[1] * zy[i])};
    b.add(t, pixels.data(), 1, distances_m[i], StepEnd::none);
  }
  // Advantages in critic units with reward_scale 2: {1, -1, 1, -1} -> {0.5, -0.5, 0.5, -0.5}.
  const BufferDiagnostics d = buffer_diagnostics(b, {1, -1, 1, -1}, sd, 2.0);
  EXPECT_DOUBLE_EQ(d.off_best_share, 0.5);  // 12 mm and 50 mm are outside the 10 mm band
  EXPECT_NEAR(d.advantage_sd, 0.5, 1e-9);
  EXPECT_NEAR(d.advantage_noise_corr[0], 1.0, 1e-5);  // the advantage follows the x noise
  EXPECT_NEAR(d.advantage_noise_corr[1], 0.0, 1e-5);  // and not the y noise
}

TEST(PpoLoss, LogProbWithOneSdPerComponent) {
  const torch::Tensor mean = torch::tensor({{0.5, -0.5}}, torch::kFloat64);
  const torch::Tensor u = mean + torch::tensor({{0.1, 0.2}}, torch::kFloat64);
  // z = (1, 1): log p = -0.5 - log 0.1 - 0.5 log 2pi  +  -0.5 - log 0.2 - 0.5 log 2pi.
  const double expected = -1.0 - std::log(0.1) - std::log(0.2) - std::log(2 * M_PI);
  EXPECT_NEAR(gaussian_log_prob(u, mean, std::array<double, 2>{0.1, 0.2}).item<double>(), expected, 1e-12);
  EXPECT_NEAR(gaussian_log_prob(u, mean, std::array<double, 2>{0.3, 0.3}).item<double>(),
              gaussian_log_prob(u, mean, 0.3).item<double>(), 1e-12);
}

PpoConfig parse(std::vector<const char*> argv) {
  argv.insert(argv.begin(), "ppo");
  argv.push_back("--init");
  argv.push_back("x.ckpt");
  CliArgs args("vpf train ppo", "");
  add_ppo_options(args);
  args.parse(static_cast<int>(argv.size()), argv.data());
  return ppo_options_from(args).config;
}

TEST(PpoOptions, EachOptionFromOneTableWithRangesAndChoices) {
  const PpoConfig d = parse({});
  EXPECT_TRUE(d.value_norm);
  EXPECT_EQ(d.completion, "bootstrap");
  EXPECT_EQ(d.reward, "eq9");  // the paper's reward stays the default
  const PpoConfig c = parse({"--noise-m", "0.02", "--reward", "graded", "--no-value-norm", "--critic-epochs", "4",
                             "--completion", "terminal", "--direction", "-x"});
  EXPECT_DOUBLE_EQ(c.noise_m, 0.02);
  EXPECT_EQ(c.reward, "graded");
  EXPECT_FALSE(c.value_norm);
  EXPECT_EQ(c.critic_epochs, 4);
  EXPECT_EQ(direction_sign(c), -1);
  EXPECT_THROW(parse({"--noise-sd", "0"}), UsageError);  // sigma <= 0
  EXPECT_THROW(parse({"--noise-m", "-0.01"}), UsageError);
  EXPECT_THROW(parse({"--reward", "linear"}), UsageError);
  EXPECT_THROW(parse({"--critic-epochs", "1.5"}), UsageError);
  EXPECT_THROW(parse({"--completion", "never"}), UsageError);
  try {
    parse({"--noise-m", "-1"});
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--noise-m"), std::string::npos) << e.what();
  }
  // Every option round-trips through the checkpoint text.
  const PpoConfig back = ppo_config_from_text(ppo_config_text(c), "t");
  EXPECT_EQ(ppo_config_text(back), ppo_config_text(c));
}

TEST(PpoOptions, AnOlderCheckpointKeepsTheBehaviourItWasTrainedWith) {
  // Written before the critic options existed: no value_norm, completion, critic_epochs ...
  const PpoConfig old = ppo_config_from_text("# ppo.update_epochs = 3\n# ppo.direction = -1\n", "old");
  EXPECT_FALSE(old.value_norm);
  EXPECT_EQ(old.completion, "terminal");
  EXPECT_EQ(old.critic_warmup, 0);
  EXPECT_EQ(old.critic_epochs, 3);  // the critic made as many passes as the actor
  EXPECT_EQ(old.direction, "-x");
  EXPECT_THROW(ppo_config_from_text("# ppo.noise_m = -2\n", "bad"), InputError);
}

}  // namespace
}  // namespace vpf::trainer
