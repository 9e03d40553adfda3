// A checkpoint whose actor takes the direction cue, run as an eval policy: the previous step
// it is given reaches its output; an actor without a cue ignores it.
#include <gtest/gtest.h>

#include <torch/torch.h>

#include "trainer/learning/checkpoint.h"
#include "trainer/learning/sl_state.h"
#include "trainer/policy/checkpoint_policy.h"

namespace vpf::policy {
namespace {

std::string saved_checkpoint(const std::string& cue, const std::string& name) {
  trainer::SlConfig config;
  config.direction_cue = cue;
  config.seed = 4;
  trainer::SlState state(config, trainer::OutputScaling::fit({{0.015, 0.0}, {0.0, 0.015}, {-0.01, 0.01}}));
  const std::string file = ::testing::TempDir() + "/" + name;
  trainer::save_sl_checkpoint(file, state);
  return file;
}

TEST(PolicyDirectionCue, TheCuedPolicyReadsThePreviousStep) {
  const CheckpointPolicy policy = load_checkpoint_policy(saved_checkpoint("previous-step", "vpf_cued.ckpt"), 1);
  EXPECT_EQ(policy.direction_cue, "previous-step");
  const std::vector<uint8_t> image(64 * 64 * 3, 90);
  const Eigen::Vector2d ahead = policy.act(image.data(), Eigen::Vector2d(0.012, 0));
  const Eigen::Vector2d back = policy.act(image.data(), Eigen::Vector2d(-0.012, 0));
  EXPECT_GT((ahead - back).norm(), 1e-9);
  // Only the direction counts: a step twice as long gives the same answer.
  EXPECT_NEAR((policy.act(image.data(), Eigen::Vector2d(0.024, 0)) - ahead).norm(), 0.0, 1e-12);
}

TEST(PolicyDirectionCue, APlainPolicyIgnoresIt) {
  const CheckpointPolicy policy = load_checkpoint_policy(saved_checkpoint("none", "vpf_plain.ckpt"), 1);
  EXPECT_EQ(policy.direction_cue, "none");
  const std::vector<uint8_t> image(64 * 64 * 3, 90);
  EXPECT_EQ(policy.act(image.data(), Eigen::Vector2d(0.012, 0)), policy.act(image.data(), Eigen::Vector2d(-0.012, 0)));
}

}  // namespace
}  // namespace vpf::policy
