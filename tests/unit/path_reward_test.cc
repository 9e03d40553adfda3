// The step reward of paper Eq. 9 at and around every threshold.
#include <cmath>

#include <gtest/gtest.h>

#include "task/path/reward.h"

namespace vpf::task {
namespace {

TEST(StepReward, PaperBands) {
  const struct {
    double distance_m;
    double reward;
  } cases[] = {
      {0.0, 10.0},  {0.0099, 10.0}, {0.01, 5.0}, {0.0199, 5.0}, {0.02, -1.0},     {0.0499, -1.0},
      {0.05, -2.0}, {0.0999, -2.0}, {0.1, -5.0}, {3.0, -5.0},   {INFINITY, -5.0},
  };
  for (const auto& c : cases) EXPECT_EQ(step_reward(c.distance_m), c.reward) << c.distance_m;
}

TEST(StepReward, ThresholdsAreStrict) {
  const RewardTable table;
  const double thresholds[] = {table.on_path_below_m, table.close_below_m, table.near_below_m, table.off_below_m};
  const double above[] = {table.close_reward, table.near_reward, table.off_reward, table.lost_reward};
  const double below[] = {table.on_path_reward, table.close_reward, table.near_reward, table.off_reward};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(step_reward(thresholds[k]), above[k]);
    EXPECT_EQ(step_reward(std::nextafter(thresholds[k], 0.0)), below[k]);
  }
}

TEST(StepReward, DefaultsAreThePapers) {
  const RewardTable t;
  EXPECT_EQ(t.on_path_below_m, 0.01);
  EXPECT_EQ(t.close_below_m, 0.02);
  EXPECT_EQ(t.near_below_m, 0.05);
  EXPECT_EQ(t.off_below_m, 0.1);
  EXPECT_EQ(t.on_path_reward, 10.0);
  EXPECT_EQ(t.close_reward, 5.0);
  EXPECT_EQ(t.near_reward, -1.0);
  EXPECT_EQ(t.off_reward, -2.0);
  EXPECT_EQ(t.lost_reward, -5.0);
  EXPECT_EQ(kAcceptableFollowingDistance_m, t.close_below_m);
}

TEST(StepReward, CustomTable) {
  RewardTable t;
  t.on_path_below_m = 0.005;
  t.lost_reward = -100.0;
  EXPECT_EQ(step_reward(0.007, t), 5.0);
  EXPECT_EQ(step_reward(0.2, t), -100.0);
}

TEST(StepReward, RejectsImpossibleDistances) {
  EXPECT_THROW(step_reward(-0.001), std::invalid_argument);
  EXPECT_THROW(step_reward(NAN), std::invalid_argument);
}

}  // namespace
}  // namespace vpf::task
