// Generated training paths: deterministic per seed, on the bench, evenly spaced, smooth
// within the radius range, clear of their own older stretches, and varied across seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "task/path/generated_paths.h"
#include "task/path/path_geometry.h"

namespace vpf::task {
namespace {

double turn_rad(const Path& p, size_t i) {  // heading change at waypoint i
  const Eigen::Vector2d a = p.waypoints_m[i] - p.waypoints_m[i - 1], b = p.waypoints_m[i + 1] - p.waypoints_m[i];
  return std::abs(std::remainder(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()), 2 * M_PI));
}

TEST(PathGenerated, SpecsNameTheirSeed) {
  EXPECT_EQ(generated_path_seed("generated", 77), 77u);
  EXPECT_EQ(generated_path_seed("generated:42", 77), 42u);
  EXPECT_EQ(generated_path_seed("train", 77), std::nullopt);
  EXPECT_EQ(generated_path_seed("my_generated.csv", 77), std::nullopt);
  EXPECT_THROW(generated_path_seed("generated:", 1), std::invalid_argument);
  EXPECT_THROW(generated_path_seed("generated:-3", 1), std::invalid_argument);
  EXPECT_THROW(generated_path_seed("generated:12x", 1), std::invalid_argument);
}

TEST(PathGenerated, SameSeedSamePathOtherSeedOtherPath) {
  const Path a = generated_path(5), b = generated_path(5), c = generated_path(6);
  EXPECT_EQ(a.waypoints_m, b.waypoints_m);
  EXPECT_EQ(a.name, "generated:5");
  EXPECT_NE(a.waypoints_m.front(), c.waypoints_m.front());
}

TEST(PathGenerated, EveryDrawKeepsTheRules) {
  double tightest_rad = 0;
  int with_straight_run = 0, corners = 0;
  for (uint64_t seed = 1; seed <= 150; ++seed) {
    const Path p = generated_path(seed);
    SCOPED_TRACE("seed " + std::to_string(seed));
    const double length_m = path_length_m(p);
    ASSERT_GE(length_m, 0.3);
    ASSERT_LE(length_m, 1.4 + 0.79);  // the goal, plus at most one piece (an arc of 30 cm x 150 deg is 0.79 m)
    for (const Eigen::Vector2d& w : p.waypoints_m) {
      ASSERT_LE(std::abs(w.x()), 0.42 + 1e-9);
      ASSERT_LE(std::abs(w.y()), 0.34 + 1e-9);
    }
    for (size_t i = 1; i < p.waypoints_m.size(); ++i)
      ASSERT_NEAR((p.waypoints_m[i] - p.waypoints_m[i - 1]).norm(), 0.012, 0.0012);
    int straight = 0;
    for (size_t i = 1; i + 1 < p.waypoints_m.size(); ++i) {
      const double turn = turn_rad(p, i);
      ASSERT_LE(turn, 70 * M_PI / 180 + 1e-3) << "a corner sharper than 70 degrees at waypoint " << i;
      if (turn > 0.012 / 0.05 + 1e-3) ++corners;
      tightest_rad = std::max(tightest_rad, turn);
      straight = turn < 1e-6 ? straight + 1 : 0;
      if (straight == 4) ++with_straight_run;
    }
    // Stretches 15 cm (plus the resampling's slack) apart along the path stay 8 cm apart on the bench.
    const size_t apart = static_cast<size_t>(0.17 / 0.012);
    for (size_t i = 0; i < p.waypoints_m.size(); ++i)
      for (size_t j = i + apart; j < p.waypoints_m.size(); ++j)
        ASSERT_GE((p.waypoints_m[i] - p.waypoints_m[j]).norm(), 0.08 - 0.005) << i << " vs " << j;
  }
  EXPECT_GT(tightest_rad, 40 * M_PI / 180);  // some draw has a sharp corner
  EXPECT_GT(corners, 100);                   // many do (a corner spans one or two waypoints)
  EXPECT_GT(with_straight_run, 30);          // and many have straight runs
}

}  // namespace
}  // namespace vpf::task
