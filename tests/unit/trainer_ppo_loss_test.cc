// PPO loss terms on hand-made batches (clipped surrogate value, gradient, clip fraction,
// approx-KL; value loss), the Gaussian log-prob, and acting vs updating consistency:
// the log-prob PpoAgent::act stores is the one the update recomputes for the same u.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>

#include <ATen/Context.h>
#include <torch/torch.h>

#include "pipeline/errors.h"
#include "tests/unit/native_bf16.h"
#include "trainer/data/expert_samples.h"
#include "trainer/learning/checkpoint.h"
#include "trainer/learning/ppo_agent.h"
#include "trainer/learning/ppo_loss.h"
#include "trainer/learning/ppo_update.h"
#include "trainer/learning/sl_config.h"

namespace vpf::trainer {
namespace {

TEST(PpoLoss, ClippedSurrogateOnAHandMadeBatch) {
  const torch::Tensor ratio = torch::tensor({1.0, 1.5, 0.5, 1.1}, torch::kFloat64);
  const torch::Tensor new_log_prob = ratio.log().requires_grad_(true);
  const torch::Tensor adv = torch::tensor({1.0, 1.0, -1.0, -1.0}, torch::kFloat64);
  const PolicyLoss pl = clipped_surrogate(new_log_prob, torch::zeros({4}, torch::kFloat64), adv, 0.2);
  // max(-A r, -A clip(r)): -1, max(-1.5, -1.2) = -1.2, max(0.5, 0.8) = 0.8, 1.1 -> mean -0.075
  EXPECT_NEAR(pl.loss.item<double>(), -0.075, 1e-12);
  EXPECT_NEAR(pl.clipfrac, 0.5, 1e-12);  // samples 1 and 2 are outside [0.8, 1.2]
  const double kl = (0.0 + (0.5 - std::log(1.5)) + (-0.5 - std::log(0.5)) + (0.1 - std::log(1.1))) / 4;
  EXPECT_NEAR(pl.approx_kl, kl, 1e-12);
  pl.loss.backward();
  // Clipped samples pass no gradient; the others -A r / 4.
  const torch::Tensor g = new_log_prob.grad();
  EXPECT_NEAR(g[0].item<double>(), -0.25, 1e-12);
  EXPECT_NEAR(g[1].item<double>(), 0.0, 1e-12);
  EXPECT_NEAR(g[2].item<double>(), 0.0, 1e-12);
  EXPECT_NEAR(g[3].item<double>(), 1.1 / 4, 1e-12);
}

TEST(PpoLoss, UnchangedPolicyHasNoKlAndNoClipping) {
  const torch::Tensor lp = torch::randn({32}, torch::kFloat64);
  const PolicyLoss pl = clipped_surrogate(lp, lp, torch::randn({32}, torch::kFloat64), 0.2);
  EXPECT_EQ(pl.approx_kl, 0.0);
  EXPECT_EQ(pl.clipfrac, 0.0);
}

TEST(PpoLoss, ValueLossPlainAndClipped) {
  const torch::Tensor v = torch::tensor({1.0, 3.0}, torch::kFloat64), old = torch::tensor({0.0, 0.0}, torch::kFloat64),
                      ret = torch::tensor({2.0, 0.0}, torch::kFloat64);
  EXPECT_NEAR(value_loss(v, old, ret, false, 0.2).item<double>(), 0.5 * (1 + 9) / 2, 1e-12);
  // clipped values 0.2, 0.2: squared errors 3.24, 0.04 -> max with 1, 9 -> 3.24, 9
  EXPECT_NEAR(value_loss(v, old, ret, true, 0.2).item<double>(), 0.5 * (3.24 + 9) / 2, 1e-12);
}

TEST(PpoLoss, GaussianLogProbByHand) {
  const double sd = 0.02, per_dim = -std::log(sd) - 0.5 * std::log(2 * M_PI);  // 2.99308...
  const torch::Tensor mean = torch::tensor({{0.1, -0.3}}, torch::kFloat64);
  EXPECT_NEAR(gaussian_log_prob(mean, mean, sd).item<double>(), 2 * per_dim, 1e-9);
  EXPECT_NEAR(gaussian_log_prob(mean + sd, mean, sd).item<double>(), 2 * per_dim - 1.0, 1e-9);  // z = 1 per dim
}

class PpoAgentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("vpf_ppo_unit_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
    file_ = (dir_ / "sl.ckpt").string();
    torch::manual_seed(3);
    Actor actor;
    torch::optim::Adam adam(actor->parameters());
    CheckpointInfo info;
    info.config_text = to_text(SlConfig{});
    info.scaling = OutputScaling::fit({{0.01, 0.0}, {0.0, 0.015}, {-0.01, 0.005}});
    save_checkpoint(file_, info, actor, adam);
    std::mt19937 gen(5);
    pixels_.resize(kN * kImageBytes);
    for (uint8_t& p : pixels_) p = static_cast<uint8_t>(gen() & 0xFF);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static constexpr int64_t kN = 32;
  std::filesystem::path dir_;
  std::string file_;
  std::vector<uint8_t> pixels_;
};

TEST_F(PpoAgentTest, ActingAndUpdatingAgreeOnTheLogProb) {
  PpoConfig c;
  PpoAgent agent(file_, false, c);
  EXPECT_FALSE(agent.critic_loaded);
  std::mt19937_64 rng(1);
  const ActBatch a = agent.act(pixels_.data(), nullptr, nullptr, kN, c.noise_sd, rng);
  ASSERT_EQ(a.action.size(), static_cast<size_t>(kN));
  torch::Tensor u = torch::empty({kN, 2});
  double sum_sq = 0;
  for (int64_t i = 0; i < kN; ++i)
    for (int d = 0; d < 2; ++d) {
      u[i][d] = a.action[i][d];
      sum_sq += std::pow(a.action[i][d] - a.mean[i][d], 2);
    }
  const double sd = std::sqrt(sum_sq / (2 * kN));
  EXPECT_GT(sd, 0.014);  // N(0, 0.02) noise, 64 draws
  EXPECT_LT(sd, 0.027);
  torch::NoGradGuard no_grad;
  agent.actor->train();  // as the update runs it (no dropout / batch norm: same output)
  const torch::Tensor recomputed =
      gaussian_log_prob(u, agent.actor->forward(agent.input(pixels_.data(), kN)), c.noise_sd);
  for (int64_t i = 0; i < kN; ++i) {
    EXPECT_NEAR(recomputed[i].item<double>(), a.log_prob[i], 1e-3) << i;  // ratio 1 before any update
    const OutputScaling::Vec clipped = {std::clamp<double>(a.action[i][0], -1, 1),
                                        std::clamp<double>(a.action[i][1], -1, 1)};
    const OutputScaling::Vec m = agent.scaling.inverse(clipped);
    EXPECT_NEAR(a.action_m[i][0], m[0], 1e-9);
    EXPECT_NEAR(a.action_m[i][1], m[1], 1e-9);
  }
}

TEST_F(PpoAgentTest, AnUpdateMovesBothNetworksAndResumes) {
  PpoConfig c;
  c.minibatch_size = 16;
  c.update_epochs = 1;
  c.critic_epochs = 3;
  c.actor_lr = c.critic_lr = 1e-3;
  PpoAgent agent(file_, false, c);
  std::mt19937_64 rng(2);
  const ActBatch a = agent.act(pixels_.data(), nullptr, nullptr, kN, c.noise_sd, rng);
  RolloutBuffer buffer(kN, 1);
  for (int64_t i = 0; i < kN; ++i) {
    Transition t{0, 0, static_cast<uint32_t>(i), a.action[i], a.mean[i], a.log_prob[i], a.value[i]};
    buffer.add(t, pixels_.data() + i * kImageBytes, i % 3 == 0 ? 10.0f : -1.0f, i % 3 == 0 ? 0.0f : 0.03f,
               i == kN - 1 ? StepEnd::terminal : StepEnd::none);
  }
  const torch::Tensor before = agent.actor->parameters().back().clone();
  const torch::Tensor critic_before = agent.critic->parameters().back().clone();
  const PpoUpdateStats s = ppo_update(agent, buffer, c, rng);
  EXPECT_EQ(s.minibatches, 2 + 3 * 2);  // actor: 1 epoch x 2 minibatches; critic: 3 x 2
  EXPECT_EQ(s.epochs_run, 1);
  EXPECT_TRUE(s.actor_trained);
  // Diagnostics: 2 of 3 steps are off Eq. 9's best band (distance 30 mm); ValueNorm saw the buffer.
  EXPECT_NEAR(s.buffer.off_best_share, 21.0 / 32.0, 1e-12);
  EXPECT_GT(s.buffer.advantage_sd, 0);
  EXPECT_GT(s.actor_step_l2, 0);
  EXPECT_TRUE(std::isfinite(s.critic_loss_before) && std::isfinite(s.critic_loss_after));
  EXPECT_LT(s.critic_loss_after, s.critic_loss_before);  // 6 Adam steps at 1e-3 on 32 targets
  EXPECT_EQ(agent.value_stats.count(), kN);
  EXPECT_TRUE(std::isfinite(s.policy_loss) && std::isfinite(s.value_loss) && std::isfinite(s.approx_kl));
  EXPECT_GT(s.value_loss, 0);
  EXPECT_FALSE(torch::equal(before, agent.actor->parameters().back()));
  EXPECT_FALSE(torch::equal(critic_before, agent.critic->parameters().back()));
  EXPECT_GT(agent.actor_distance_to(file_), 0);

  const std::string ppo_file = (dir_ / "ppo.ckpt").string();
  agent.save(ppo_file, 7, c);
  PpoAgent resumed(ppo_file, true, PpoConfig{});
  EXPECT_TRUE(resumed.critic_loaded);
  EXPECT_EQ(resumed.episodes_done, 7);
  EXPECT_EQ(resumed.resumed_config.minibatch_size, 16);
  EXPECT_EQ(resumed.actor_distance_to(ppo_file), 0.0);
  EXPECT_TRUE(torch::equal(agent.critic->parameters().back(), resumed.critic->parameters().back()));
  // The critic's return statistics travel with it (resuming is exact).
  EXPECT_EQ(resumed.value_stats.count(), kN);
  EXPECT_DOUBLE_EQ(resumed.value_stats.mean(), agent.value_stats.mean());
  EXPECT_DOUBLE_EQ(resumed.value_stats.sd(), agent.value_stats.sd());
  EXPECT_THROW(PpoAgent(file_, true, c), InputError);  // an SL checkpoint cannot be resumed as PPO
}

TEST_F(PpoAgentTest, WarmUpTrainsTheCriticAloneAndNoiseInMetresFollowsTheScaling) {
  PpoConfig c;
  c.minibatch_size = 16;
  c.critic_epochs = 1;
  c.noise_m = 0.02;  // paper §5's 0.02 read as metres
  PpoAgent agent(file_, false, c);
  const PpoAgent::Sd sd = agent.exploration_sd(c);
  for (int d = 0; d < 2; ++d) EXPECT_NEAR(sd[d] * agent.scaling.metres_per_unit(d), 0.02, 1e-12) << d;
  std::mt19937_64 rng(3);
  const ActBatch a = agent.act(pixels_.data(), nullptr, nullptr, kN, sd, rng);
  RolloutBuffer buffer(kN, 1);
  for (int64_t i = 0; i < kN; ++i) {
    Transition t{0, 0, static_cast<uint32_t>(i), a.action[i], a.mean[i], a.log_prob[i], a.value[i]};
    buffer.add(t, pixels_.data() + i * kImageBytes, 10.0f, 0.001f, StepEnd::none);
  }
  buffer.set_bootstrap(kN - 1, 0.0f);
  const auto actor_before = agent.actor_snapshot();
  const PpoUpdateStats s = ppo_update(agent, buffer, c, rng, /*train_actor=*/false);
  EXPECT_FALSE(s.actor_trained);
  EXPECT_EQ(s.epochs_run, 0);
  EXPECT_EQ(s.minibatches, 2);
  EXPECT_EQ(agent.actor_distance_to(actor_before), 0.0);
  EXPECT_EQ(s.actor_step_l2, 0.0);
  EXPECT_EQ(s.buffer.off_best_share, 0.0);
}

// --precision bf16: the update recomputes the behaviour log-probs in bf16, so an actor that
// does not move (learning rate 0) keeps its ratio near 1 at paper §5's sigma 0.02, where the
// bf16 rounding of the mean alone (an ulp is 0.002 at 0.5) would shift the log-probs. One
// update of `n` transitions; its stats.
PpoUpdateStats bf16_update_of_an_actor_that_does_not_move(const std::string& file, const uint8_t* pixels, int64_t n) {
  PpoConfig c;
  c.minibatch_size = n;
  c.update_epochs = 1;
  c.critic_epochs = 1;
  c.noise_sd = 0.02;
  c.actor_lr = c.actor_lr_late = 0;
  c.precision = "bf16";
  PpoAgent agent(file, false, c);
  {  // means of a trained actor's size (|mu| ~ 0.5, where a bf16 ulp is 0.002), not ~0.01
    torch::NoGradGuard no_grad;
    for (auto& p : agent.actor->named_parameters())
      if (p.key().find("dense3") != std::string::npos) p.value().mul_(40);
  }
  std::mt19937_64 rng(5);
  const PpoAgent::Sd sd = agent.exploration_sd(c);
  const ActBatch a = agent.act(pixels, nullptr, nullptr, n, sd, rng);
  double mean_abs = 0;
  for (const auto& m : a.mean) mean_abs += (std::abs(m[0]) + std::abs(m[1])) / (2.0 * n);
  EXPECT_GT(mean_abs, 0.3);  // the bound is unchanged; EXPECT, as a helper that returns a value cannot ASSERT
  RolloutBuffer buffer(n, 1);
  for (int64_t i = 0; i < n; ++i) {
    Transition t{0, 0, static_cast<uint32_t>(i), a.action[i], a.mean[i], a.log_prob[i], a.value[i]};
    buffer.add(t, pixels + i * kImageBytes, 10.0f - static_cast<float>(i % 3), 0.001f, StepEnd::none);
  }
  buffer.set_bootstrap(n - 1, 0.0f);
  const PpoUpdateStats s = ppo_update(agent, buffer, c, rng, /*train_actor=*/true);
  EXPECT_TRUE(s.actor_trained);
  EXPECT_TRUE(std::isfinite(s.value_loss));
  for (const torch::Tensor& p : agent.actor->parameters()) EXPECT_EQ(p.scalar_type(), torch::kFloat32);
  return s;
}

TEST_F(PpoAgentTest, Bf16UpdatesSeeTheirOwnBehaviourLogProbs) {
  VPF_SKIP_UNLESS_NATIVE_BF16();
  const PpoUpdateStats s = bf16_update_of_an_actor_that_does_not_move(file_, pixels_.data(), kN);
  // Measured: 2.6e-4 and 0 (bf16 kernels round a little differently per batch shape); with
  // the rollout's fp32 log-probs instead, 3.3e-3 and 3 % of the samples clipped.
  EXPECT_EQ(s.clipfrac, 0.0);
  EXPECT_LT(std::abs(s.approx_kl), 1e-3);  // fp32 behaviour log-probs: ~1e-2
}

// The same on libtorch's generic bf16 kernels, the ones a CPU without native bf16 runs (there
// libtorch uses no oneDNN for bf16; disabling oneDNN takes that path on any CPU). Its
// convolutions round differently per memory layout: when the update's minibatches were NCHW
// (index_select drops channels-last) and the recompute channels-last, this gave clipfrac
// 0.34 and approx-KL 0.014 before any step, as on a Zen 3; with one layout, 0 and 0.
TEST_F(PpoAgentTest, Bf16OnTheGenericKernelsSeesItsOwnBehaviourLogProbs) {
  constexpr int64_t kFew = 8;  // those kernels are ~24x slower than fp32
  const bool mkldnn_was = at::globalContext().userEnabledMkldnn();
  at::globalContext().setUserEnabledMkldnn(false);
  const PpoUpdateStats s = bf16_update_of_an_actor_that_does_not_move(file_, pixels_.data(), kFew);
  at::globalContext().setUserEnabledMkldnn(mkldnn_was);
  EXPECT_EQ(s.clipfrac, 0.0);
  EXPECT_LT(std::abs(s.approx_kl), 1e-3);
}

}  // namespace
}  // namespace vpf::trainer
