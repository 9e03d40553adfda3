// Episode rules: reward and distance per step, end conditions, totals.
#include "task/episode_tracker.h"

#include <gtest/gtest.h>

namespace vpf::task {
namespace {

Path straight_path() {  // 0.5 m along x, 1 cm apart
  Path path{"straight", {}};
  for (int i = 0; i <= 50; ++i) path.waypoints_m.emplace_back(-0.25 + 0.01 * i, 0.0);
  return path;
}

TEST(EpisodeTracker, OnPathStepsEarnTheTopRewardAndCompleteAtTheEnd) {
  EpisodeTracker tracker;
  tracker.begin(straight_path(), EpisodeRules{}, {-0.25, 0.0});
  StepOutcome last;
  for (int i = 1; i <= 50 && !last.ended(); ++i) last = tracker.on_step({-0.25 + 0.01 * i, 0.0}, 0.032, 0.5);
  EXPECT_EQ(last.reason, msg::END_PATH_COMPLETE);
  EXPECT_DOUBLE_EQ(last.reward, 10.0);
  EXPECT_NEAR(last.progress, 1.0, 0.03);
  // Within 1 cm of the end counts as complete: step 49 (x = 0.24) or, by rounding, 50.
  const double steps = tracker.steps();
  EXPECT_GE(steps, 49);
  EXPECT_LE(steps, 50);
  EXPECT_DOUBLE_EQ(tracker.total_reward(), 10.0 * steps);
  EXPECT_NEAR(tracker.energy_j(), 0.5 * steps, 1e-9);
  EXPECT_NEAR(tracker.duration_s(), 0.032 * steps, 1e-9);
}

TEST(EpisodeTracker, DistanceIsToThePolylineAndRewardFollowsEq9) {
  EpisodeTracker tracker;
  tracker.begin(straight_path(), EpisodeRules{}, {-0.25, 0.0});
  StepOutcome s = tracker.on_step({-0.2, 0.015}, 0.032, 0);
  EXPECT_NEAR(s.distance_m, 0.015, 1e-12);
  EXPECT_DOUBLE_EQ(s.reward, 5.0);
  s = tracker.on_step({-0.19, -0.04}, 0.032, 0);
  EXPECT_NEAR(s.distance_m, 0.04, 1e-12);
  EXPECT_DOUBLE_EQ(s.reward, -1.0);
  EXPECT_NEAR(tracker.mean_distance_m(), 0.0275, 1e-12);
}

TEST(EpisodeTracker, OffTrackEndsTheEpisode) {
  EpisodeTracker tracker;
  tracker.begin(straight_path(), EpisodeRules{}, {-0.25, 0.0});
  const StepOutcome s = tracker.on_step({-0.2, 0.11}, 0.032, 0);
  EXPECT_EQ(s.reason, msg::END_OFF_TRACK);
  EXPECT_DOUBLE_EQ(s.reward, -5.0);
}

TEST(EpisodeTracker, StepLimitTruncates) {
  EpisodeRules rules;
  rules.max_steps = 3;
  EpisodeTracker tracker;
  tracker.begin(straight_path(), rules, {-0.25, 0.0});
  tracker.on_step({-0.25, 0.0}, 0.032, 0);
  tracker.on_step({-0.25, 0.0}, 0.032, 0);
  EXPECT_EQ(tracker.on_step({-0.25, 0.0}, 0.032, 0).reason, msg::END_STEP_LIMIT);
}

TEST(EpisodeTracker, ProgressNeverJumpsToANearbyLaterBranch) {
  // A U-turn: out along y = 0, back along y = 0.03. A TCP at the start of the path is
  // 3 cm from the return leg's end but its progress must stay near zero.
  Path u{"u", {}};
  for (int i = 0; i <= 30; ++i) u.waypoints_m.emplace_back(0.01 * i, 0.0);
  for (int i = 30; i >= 0; --i) u.waypoints_m.emplace_back(0.01 * i, 0.03);
  EpisodeTracker tracker;
  tracker.begin(u, EpisodeRules{}, {0.0, 0.0});
  const StepOutcome s = tracker.on_step({0.01, 0.02}, 0.032, 0);  // nearer the return leg
  EXPECT_LT(s.progress, 0.05);
  EXPECT_NEAR(s.distance_m, 0.01, 1e-12);  // Eq. 10 still uses the nearest point
}

}  // namespace
}  // namespace vpf::task
