// GAE and returns (trainer/learning/ppo_gae.h) against hand-computed values: terminal
// (V_next = 0), truncated and buffer-cut (bootstrap), lambda = 1 (the discounted return
// of paper §5), interleaved envs; the PPO config text and the hybrid argument split.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pipeline/errors.h"
#include "trainer/data/expert_samples.h"
#include "trainer/learning/hybrid_command.h"
#include "trainer/learning/ppo_config.h"
#include "trainer/learning/ppo_gae.h"
#include "trainer/learning/sl_config.h"

namespace vpf::trainer {
namespace {

const std::vector<float> kRewards = {1, 2, 3};
const std::vector<float> kValues = {0.5f, 1.0f, 1.5f};
const std::vector<int64_t> kChain = {1, 2, -1};

TEST(PpoGae, TerminalStepBootstrapsWithZero) {
  // gamma 0.9, lambda 0.8: delta2 = 3 - 1.5 = 1.5; delta1 = 2 + 0.9*1.5 - 1 = 2.35,
  // A1 = 2.35 + 0.72*1.5 = 3.43; delta0 = 1 + 0.9*1 - 0.5 = 1.4, A0 = 1.4 + 0.72*3.43 = 3.8696.
  const GaeResult g = compute_gae(kRewards, kValues, {StepEnd::none, StepEnd::none, StepEnd::terminal}, kChain,
                                  {0, 0, 99.0f}, 3, 0.9, 0.8);  // bootstrap ignored when terminal
  EXPECT_NEAR(g.advantages[2], 1.5, 1e-5);
  EXPECT_NEAR(g.advantages[1], 3.43, 1e-5);
  EXPECT_NEAR(g.advantages[0], 3.8696, 1e-5);
  EXPECT_NEAR(g.returns[0], 3.8696 + 0.5, 1e-5);
  EXPECT_NEAR(g.returns[2], 3.0, 1e-5);
}

TEST(PpoGae, TruncatedAndBufferCutStepsBootstrap) {
  // V_next = 2: delta2 = 3 + 1.8 - 1.5 = 3.3; A1 = 2.35 + 0.72*3.3 = 4.726; A0 = 1.4 + 0.72*4.726.
  for (StepEnd last : {StepEnd::truncated, StepEnd::none}) {
    const GaeResult g =
        compute_gae(kRewards, kValues, {StepEnd::none, StepEnd::none, last}, kChain, {0, 0, 2.0f}, 3, 0.9, 0.8);
    EXPECT_NEAR(g.advantages[2], 3.3, 1e-5);
    EXPECT_NEAR(g.advantages[1], 4.726, 1e-5);
    EXPECT_NEAR(g.advantages[0], 1.4 + 0.72 * 4.726, 1e-5);
  }
}

TEST(PpoGae, LambdaOneGivesTheDiscountedReturn) {
  const GaeResult g =
      compute_gae(kRewards, kValues, {StepEnd::none, StepEnd::none, StepEnd::terminal}, kChain, {0, 0, 0}, 3, 0.9, 1.0);
  EXPECT_NEAR(g.returns[0], 1 + 0.9 * 2 + 0.81 * 3, 1e-5);  // paper §5: R_t = sum gamma^(i-t) r_i
  EXPECT_NEAR(g.returns[1], 2 + 0.9 * 3, 1e-5);
}

TEST(PpoGae, EpisodeBoundaryStopsTheSum) {
  // Step 0 ends its episode (terminal): step 1 (a new episode) must not leak into A0.
  const GaeResult g =
      compute_gae({1, 5}, {0, 0}, {StepEnd::terminal, StepEnd::terminal}, {-1, -1}, {0, 0}, 2, 0.9, 0.8);
  EXPECT_NEAR(g.advantages[0], 1.0, 1e-6);
  EXPECT_NEAR(g.advantages[1], 5.0, 1e-6);
}

TEST(PpoGae, InterleavedEnvsInTheBufferMatchSeparateRuns) {
  RolloutBuffer b(6, 2);
  const std::vector<uint8_t> pixels(kImageBytes, 7);
  // env 0: steps 0,1,2 (last terminal); env 1: steps 0,1 (cut by the buffer, bootstrap 2).
  const auto add = [&](uint32_t env, uint32_t step, float r, float v, StepEnd end) {
    Transition t;
    t.env_index = env;
    t.episode = 3;
    t.step = step;
    t.value = v;
    b.add(t, pixels.data(), r, 0.0f, end);
  };
  add(0, 0, 1, 0.5f, StepEnd::none);
  add(1, 0, 4, 0.0f, StepEnd::none);
  add(0, 1, 2, 1.0f, StepEnd::none);
  add(1, 1, 5, 1.0f, StepEnd::none);
  add(0, 2, 3, 1.5f, StepEnd::terminal);
  b.set_bootstrap(b.last_of_env(1), 2.0f);
  EXPECT_EQ(b.next_in_episode(), (std::vector<int64_t>{2, 3, 4, -1, -1, -1}));
  const GaeResult g = compute_gae(b, 0.9, 0.8);
  EXPECT_NEAR(g.advantages[0], 3.8696, 1e-5);
  EXPECT_NEAR(g.advantages[4], 1.5, 1e-5);
  // env 1: delta1 = 5 + 1.8 - 1 = 5.8; delta0 = 4 + 0.9 - 0 = 4.9, A0 = 4.9 + 0.72*5.8.
  EXPECT_NEAR(g.advantages[3], 5.8, 1e-5);
  EXPECT_NEAR(g.advantages[1], 4.9 + 0.72 * 5.8, 1e-5);
  // --reward-scale: rewards x 0.5 against the same values (the critic's own units).
  const GaeResult half = compute_gae(b, 0.9, 0.8, 0.5);
  EXPECT_NEAR(half.advantages[3], 2.5 + 1.8 - 1.0, 1e-5);  // delta1 = 0.5*5 + 0.9*2 - 1
  EXPECT_NEAR(half.returns[3], half.advantages[3] + 1.0, 1e-5);
  b.clear();
  EXPECT_EQ(b.size(), 0);
  EXPECT_EQ(b.last_of_env(0), -1);
}

TEST(PpoGae, ExplainedVariance) {
  const std::vector<float> returns = {1, 2, 3, 4};
  EXPECT_NEAR(explained_variance(returns, returns, 4), 1.0, 1e-12);
  EXPECT_NEAR(explained_variance({5, 5, 5, 5}, returns, 4), 0.0, 1e-12);
  EXPECT_LT(explained_variance({4, 3, 2, 1}, returns, 4), 0.0);  // worse than a constant
  EXPECT_TRUE(std::isnan(explained_variance({0, 0}, {1, 1}, 2)));
}

TEST(PpoConfigText, RoundTripsAndStaysReadableAsAnSlConfig) {
  PpoConfig c;
  c.buffer_size = 64;
  c.noise_sd = 0.05;
  c.path = "/tmp/p.csv";
  c.direction = "-x";
  c.clip_value_loss = true;
  c.reward_scale = 0.01;
  const std::string text = to_text(SlConfig{}) + ppo_config_text(c);
  const PpoConfig r = ppo_config_from_text(text, "t");
  EXPECT_EQ(r.buffer_size, 64);
  EXPECT_DOUBLE_EQ(r.noise_sd, 0.05);
  EXPECT_EQ(r.path, "/tmp/p.csv");
  EXPECT_EQ(r.direction, "-x");
  EXPECT_EQ(direction_sign(r), -1);
  EXPECT_TRUE(r.clip_value_loss);
  EXPECT_DOUBLE_EQ(r.reward_scale, 0.01);
  EXPECT_EQ(sl_config_from_text(text, "t").action_frame, "camera");  // eval reads PPO checkpoints too
  EXPECT_THROW(ppo_config_from_text(to_text(SlConfig{}), "t"), InputError);
  EXPECT_THROW(ppo_config_from_text("# ppo.bogus = 1\n", "t"), InputError);
  const auto [a_early, c_early] = ppo_learning_rates(c, 149);
  const auto [a_late, c_late] = ppo_learning_rates(c, 150);
  EXPECT_DOUBLE_EQ(a_early, 1e-6);  // paper §5
  EXPECT_DOUBLE_EQ(c_early, 3e-4);  // [ours] on standardised targets (paper §5: 2e-6)
  EXPECT_DOUBLE_EQ(a_late, 5e-7);
  EXPECT_DOUBLE_EQ(c_late, 1e-4);
}

TEST(HybridPlan, RoutesOptionsToEachStage) {
  const char* argv[] = {"hybrid",        "--out", "/tmp/h",       "--sl-epochs", "7",        "--ppo-epochs", "3",
                        "--episodes",    "2",     "--env-ids",    "0,1",         "--domain", "165",          "--quiet",
                        "--buffer-size", "64",    "--batch-size", "16"};
  const HybridPlan p = plan_hybrid(18, argv);
  EXPECT_EQ(p.sl_checkpoint, "/tmp/h/sl/actor_sl_epoch0007.ckpt");
  EXPECT_EQ(p.sl_args,
            (std::vector<std::string>{"sl", "--out", "/tmp/h/sl", "--epochs", "7", "--checkpoint-at", "7", "--episodes",
                                      "2", "--domain", "165", "--quiet", "--batch-size", "16"}));
  EXPECT_EQ(p.ppo_args, (std::vector<std::string>{"ppo", "--init", "/tmp/h/sl/actor_sl_epoch0007.ckpt", "--out",
                                                  "/tmp/h/ppo", "--epochs", "3", "--env-ids", "0,1", "--domain", "165",
                                                  "--quiet", "--buffer-size", "64"}));
  // The realism the data came from and the training precision are both trainers' business.
  const char* shared[] = {"hybrid", "--realism", "kr6-rsi", "--precision", "bf16"};
  const HybridPlan q = plan_hybrid(5, shared);
  const std::vector<std::string> both = {"--realism", "kr6-rsi", "--precision", "bf16"};
  EXPECT_TRUE(std::equal(both.begin(), both.end(), q.sl_args.end() - 4));
  EXPECT_TRUE(std::equal(both.begin(), both.end(), q.ppo_args.end() - 4));
  const char* bad[] = {"hybrid", "--epochs", "3"};
  EXPECT_THROW(plan_hybrid(3, bad), UsageError);
  EXPECT_THROW(parse_env_ids("0,,1"), UsageError);
  EXPECT_THROW(parse_env_ids("1,1"), UsageError);
  EXPECT_EQ(parse_env_ids("3,1"), (std::vector<uint32_t>{3, 1}));
}

}  // namespace
}  // namespace vpf::trainer
