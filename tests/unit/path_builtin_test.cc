// The built-in paths meet the paper's facts (paper §3) and the project's layout rules.
#include <algorithm>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "task/path/builtin_paths.h"
#include "task/path/path_geometry.h"
#include "task/path/path_validation.h"

namespace vpf::task {
namespace {

double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

// Closest approach between stretches of the path more than `min_arc_gap_m` apart along
// it: small values mean two branches would show up in one camera image.
double closest_approach_m(const Path& path, double min_arc_gap_m) {
  const PathIndex index(path);
  const auto& w = path.waypoints_m;
  const auto& s = index.cumulative_arc_length_m();
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < w.size(); ++i) {
    for (std::size_t j = 0; j + 1 < w.size(); ++j) {
      if (std::abs(s[i] - s[j]) < min_arc_gap_m || std::abs(s[i] - s[j + 1]) < min_arc_gap_m) {
        continue;
      }
      closest = std::min(closest, point_segment_distance(w[i], w[j], w[j + 1]));
    }
  }
  return closest;
}

TEST(BuiltinTrainingPath, Has362WaypointsFrom16Pieces) {
  const Path path = builtin_training_path();
  EXPECT_EQ(path.name, "train");
  EXPECT_EQ(path.waypoints_m.size(), 362u);
  const auto pieces = builtin_training_pieces();
  ASSERT_EQ(pieces.size(), 16u);
  // Every junction between pieces is itself a waypoint (corners are drawn sharp).
  for (const PieceCurve& piece : pieces) {
    const Eigen::Vector2d end = piece(1.0);
    const bool found = std::any_of(path.waypoints_m.begin(), path.waypoints_m.end(),
                                   [&](const Eigen::Vector2d& w) { return (w - end).norm() < 1e-12; });
    EXPECT_TRUE(found) << "junction (" << end.transpose() << ") is not a waypoint";
  }
}

TEST(BuiltinTrainingPath, ConsecutiveWaypointsAre1To2CmApart) {
  const Path path = builtin_training_path();
  for (std::size_t i = 1; i < path.waypoints_m.size(); ++i) {
    const double spacing_m = (path.waypoints_m[i] - path.waypoints_m[i - 1]).norm();
    EXPECT_GE(spacing_m, 0.01) << "step " << i;
    EXPECT_LE(spacing_m, 0.02) << "step " << i;
  }
}

TEST(BuiltinTrainingPath, FitsTheWorkbenchAndPassesValidation) {
  const Path path = builtin_training_path();
  for (const Eigen::Vector2d& w : path.waypoints_m) {
    EXPECT_LE(std::abs(w.x()), 0.5);
    EXPECT_LE(std::abs(w.y()), 0.42);
  }
  PathLimits strict;
  strict.min_spacing_m = 0.01;
  strict.max_spacing_m = 0.02;
  EXPECT_NO_THROW(validate_path(path, strict, "train"));
}

TEST(BuiltinTrainingPath, BranchesNeverComeCloserThan8Cm) {
  // Stretches more than 25 cm apart along the path stay 8 cm apart on the bench (rows are
  // designed >= 10 cm apart); nearer stretches are the two legs of one corner.
  EXPECT_GE(closest_approach_m(builtin_training_path(), 0.25), 0.08);
}

TEST(BuiltinTrainingPath, ContainsCorners) {
  // What a policy must learn: direction changes of more than 80° between steps.
  const auto& w = builtin_training_path().waypoints_m;
  int sharp_turns = 0;
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    const Eigen::Vector2d a = (w[i] - w[i - 1]).normalized(), b = (w[i + 1] - w[i]).normalized();
    if (a.dot(b) < std::cos(80.0 * M_PI / 180.0)) ++sharp_turns;
  }
  EXPECT_GE(sharp_turns, 3);
}

TEST(BuiltinTestPath, Has145StepsFrom5Pieces) {
  const Path path = builtin_test_path();
  EXPECT_EQ(path.name, "test");
  EXPECT_EQ(path.waypoints_m.size(), 146u);
  EXPECT_EQ(builtin_test_pieces().size(), 5u);
}

TEST(BuiltinTestPath, Spans920By760MmCentredOnTheBench) {
  const auto& w = builtin_test_path().waypoints_m;
  Eigen::Vector2d lo = w.front(), hi = w.front();
  for (const Eigen::Vector2d& p : w) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_NEAR(hi.x() - lo.x(), 0.920, 1e-12);
  EXPECT_NEAR(hi.y() - lo.y(), 0.760, 1e-12);
  EXPECT_NEAR(hi.x() + lo.x(), 0.0, 1e-12);
  EXPECT_NEAR(hi.y() + lo.y(), 0.0, 1e-12);
  EXPECT_EQ(w.front(), Eigen::Vector2d(-0.46, -0.38));
  EXPECT_EQ(w.back(), Eigen::Vector2d(0.46, 0.38));
}

TEST(BuiltinTestPath, IsAFunctionOfXTraversedInPlusX) {
  const auto& w = builtin_test_path().waypoints_m;
  for (std::size_t i = 1; i < w.size(); ++i) EXPECT_GT(w[i].x(), w[i - 1].x()) << "step " << i;
  EXPECT_NO_THROW(validate_path(builtin_test_path(), PathLimits{}, "test"));
}

TEST(BuiltinPaths, AreDeterministic) {
  EXPECT_EQ(builtin_training_path().waypoints_m, builtin_training_path().waypoints_m);
  EXPECT_EQ(builtin_test_path().waypoints_m, builtin_test_path().waypoints_m);
}

TEST(BuiltinPaths, AreFoundByName) {
  EXPECT_EQ(builtin_path("train").waypoints_m, builtin_training_path().waypoints_m);
  EXPECT_EQ(builtin_path("test").waypoints_m, builtin_test_path().waypoints_m);
  EXPECT_THAT(builtin_path_names(), testing::ElementsAre("train", "test", "uturn", "spiral", "sarcs", "corners"));
}

TEST(BuiltinPaths, UnknownNameListsTheValidOnes) {
  try {
    builtin_path("training");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("'training'"));
    EXPECT_THAT(e.what(), testing::HasSubstr("train, test"));
  }
}

TEST(BuiltinPaths, ReversedRunsTheOtherWay) {
  const Path forward = builtin_test_path();
  const Path backward = reversed(forward);
  EXPECT_EQ(backward.name, forward.name);
  ASSERT_EQ(backward.waypoints_m.size(), forward.waypoints_m.size());
  EXPECT_EQ(backward.waypoints_m.front(), forward.waypoints_m.back());
  EXPECT_EQ(backward.waypoints_m.back(), forward.waypoints_m.front());
  EXPECT_EQ(reversed(backward).waypoints_m, forward.waypoints_m);
}

}  // namespace
}  // namespace vpf::task
