// The trainer's EnvDriver knows when an env has begun the episode of its last reset (its
// BEGIN on vpf/episode, with the reset's seed, direction and mode), so the PPO collector and
// vpf eval never resend a begun reset: the gateway drives to the path's start first, and a
// resent reset would restart that drive. A BEGIN of someone else's reset does not count.
// DDS domain: 186.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <thread>

#include "pipeline/stop.h"
#include "sim_publisher/env/sim_node.h"
#include "tests/integration/dds_test_support.h"
#include "trainer/data/env_driver.h"

namespace vpf::testing {
namespace {

constexpr uint32_t kDomain = 186;

bool becomes(const std::function<bool()>& condition) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

TEST(EnvDriverResets, ABegunResetIsKnownAndAnotherTrainersIsNot) {
  sim::SimConfig config;
  config.mode = sim::SimMode::env;
  config.env_id = 3;
  config.path = "test";
  config.quiet = true;
  Participant env_participant(test_dds(kDomain));
  std::thread env([&] { sim::run_env(config, env_participant); });

  Participant ours(test_dds(kDomain)), theirs(test_dds(kDomain));
  trainer::EnvDriver driver(ours, {3}), other(theirs, {3});
  ASSERT_TRUE(driver.wait_matched(std::chrono::seconds(10)));
  ASSERT_TRUE(other.wait_matched(std::chrono::seconds(10)));
  EXPECT_FALSE(driver.reset_begun(0)) << "no reset sent yet";

  trainer::ResetSpec spec;
  spec.path = "test";
  spec.seed = 5;
  spec.mode = msg::MODE_EVAL;
  driver.reset(0, spec);
  EXPECT_TRUE(becomes([&] { return driver.reset_begun(0); })) << "the env's BEGIN for our reset";

  trainer::ResetSpec foreign = spec;
  foreign.seed = 9;
  other.reset(0, foreign);
  EXPECT_TRUE(becomes([&] { return other.reset_begun(0); }));
  EXPECT_TRUE(becomes([&] { return !driver.reset_begun(0); })) << "their BEGIN is not ours";

  driver.reset(0, spec);
  EXPECT_TRUE(becomes([&] { return driver.reset_begun(0); })) << "a second reset of ours, begun again";
  driver.close_all();
  env.join();
}

}  // namespace
}  // namespace vpf::testing
