// Distance to the path (paper Eq. 10), arc length and the windowed projection.
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "task/path/builtin_paths.h"
#include "task/path/path_geometry.h"

namespace vpf::task {
namespace {

const Path kLine{"line", {{0.0, 0.0}, {1.0, 0.0}}};
const Path kCorner{"L", {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}}};
// Out along y = 0, back along y = 0.1: two branches 10 cm apart.
const Path kHairpin{"hairpin", {{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.1}, {0.0, 0.1}}};

TEST(PathGeometry, Length) {
  EXPECT_DOUBLE_EQ(path_length_m(kCorner), 2.0);
  EXPECT_DOUBLE_EQ(path_length_m(Path{"345", {{0, 0}, {0.3, 0.4}, {0.3, 0.4}}}), 0.5);
  EXPECT_EQ(path_length_m(Path{}), 0.0);
}

TEST(PathGeometry, PointBesideASegment) {
  const PathProjection p = project_onto_path(kLine, {0.3, 0.2});
  EXPECT_DOUBLE_EQ(p.distance_m, 0.2);
  EXPECT_DOUBLE_EQ(p.arc_length_m, 0.3);
  EXPECT_EQ(p.segment_index, 0u);
  EXPECT_EQ(p.closest_point_m, Eigen::Vector2d(0.3, 0.0));
  EXPECT_EQ(p.tangent, Eigen::Vector2d(1.0, 0.0));
}

TEST(PathGeometry, PointBeyondAnEndpoint) {
  const PathProjection after = project_onto_path(kLine, {1.3, 0.4});
  EXPECT_DOUBLE_EQ(after.distance_m, 0.5);
  EXPECT_DOUBLE_EQ(after.arc_length_m, 1.0);
  EXPECT_EQ(after.closest_point_m, Eigen::Vector2d(1.0, 0.0));
  const PathProjection before = project_onto_path(kLine, {-0.3, -0.4});
  EXPECT_DOUBLE_EQ(before.distance_m, 0.5);
  EXPECT_DOUBLE_EQ(before.arc_length_m, 0.0);
}

TEST(PathGeometry, PointsAtACorner) {
  // Outside the corner: the vertex is nearest, equally for both segments; the earlier wins.
  const PathProjection outside = project_onto_path(kCorner, {1.3, -0.4});
  EXPECT_DOUBLE_EQ(outside.distance_m, 0.5);
  EXPECT_DOUBLE_EQ(outside.arc_length_m, 1.0);
  EXPECT_EQ(outside.segment_index, 0u);
  // Inside the corner, nearer the first leg, then nearer the second.
  const PathProjection first = project_onto_path(kCorner, {0.9, 0.05});
  EXPECT_NEAR(first.distance_m, 0.05, 1e-15);
  EXPECT_NEAR(first.arc_length_m, 0.9, 1e-15);
  const PathProjection second = project_onto_path(kCorner, {0.95, 0.3});
  EXPECT_NEAR(second.distance_m, 0.05, 1e-15);
  EXPECT_NEAR(second.arc_length_m, 1.3, 1e-15);
  EXPECT_EQ(second.segment_index, 1u);
  EXPECT_EQ(second.tangent, Eigen::Vector2d(0.0, 1.0));
  // On the vertex itself.
  EXPECT_EQ(project_onto_path(kCorner, {1.0, 0.0}).distance_m, 0.0);
}

TEST(PathGeometry, DuplicatePointsBorrowATangent) {
  const PathIndex index(Path{"dup", {{0, 0}, {0, 0}, {0.1, 0}, {0.1, 0}, {0.1, 0.1}}});
  const PathProjection p = index.project({-0.1, 0.0});
  EXPECT_DOUBLE_EQ(p.distance_m, 0.1);
  EXPECT_EQ(p.tangent, Eigen::Vector2d(1.0, 0.0));
  EXPECT_DOUBLE_EQ(index.length_m(), 0.2);
  EXPECT_EQ(index.tangent_at(0.1), Eigen::Vector2d(0.0, 1.0));
}

TEST(PathGeometry, WindowKeepsProgressOnTheCurrentBranch) {
  // Nearer the return branch, but coming from arc length 0.2 on the outward one.
  const Eigen::Vector2d tcp(0.2, 0.06);
  const PathProjection global = project_onto_path(kHairpin, tcp);
  EXPECT_NEAR(global.distance_m, 0.04, 1e-15);
  EXPECT_NEAR(global.arc_length_m, 1.9, 1e-15);
  const PathProjection near = project_onto_path_near(kHairpin, tcp, 0.2, 0.3);
  EXPECT_NEAR(near.distance_m, 0.06, 1e-15);
  EXPECT_NEAR(near.arc_length_m, 0.2, 1e-15);
  EXPECT_EQ(near.segment_index, 0u);
}

TEST(PathGeometry, WindowIsClippedWithinASegment) {
  const PathIndex index(kLine);
  const PathProjection p = index.project_near({0.8, 0.0}, 0.2, 0.1);
  EXPECT_NEAR(p.arc_length_m, 0.3, 1e-15);
  EXPECT_NEAR(p.distance_m, 0.5, 1e-15);
  EXPECT_NEAR(index.project_near({0.8, 0.1}, 0.2, 0.0).arc_length_m, 0.2, 1e-15);
  // Previous arc length off the path is clamped onto it.
  EXPECT_NEAR(index.project_near({0.5, 0.0}, 7.0, 0.1).arc_length_m, 0.9, 1e-15);
  EXPECT_THROW(index.project_near({0, 0}, 0.0, -0.1), std::invalid_argument);
  EXPECT_THROW(index.project_near({0, 0}, NAN, 0.1), std::invalid_argument);
}

// vpf/path_state's numbers, by hand on the straight line and the hairpin.
TEST(PathGeometry, PoseRelativeToThePath) {
  const PathIndex line(kLine);
  PathRelativePose r = relative_to_path(line, {0.3, 0.02}, 0.1, 0.3, 0.1);
  EXPECT_NEAR(r.lateral_offset_m, 0.02, 1e-12);  // left of +x travel
  EXPECT_NEAR(r.heading_error_rad, 0.1, 1e-12);
  EXPECT_NEAR(r.to_go_m, 0.7, 1e-12);
  EXPECT_NEAR(r.progress, 0.3, 1e-12);
  r = relative_to_path(line, {0.3, -0.005}, 2 * M_PI - 0.1, 0.25, 0.1);
  EXPECT_NEAR(r.lateral_offset_m, -0.005, 1e-12);  // right
  EXPECT_NEAR(r.heading_error_rad, -0.1, 1e-12);   // wrapped
  EXPECT_NEAR(r.to_go_m, 0.75, 1e-12);             // from the arc length reached, not the nearest point
  EXPECT_NEAR(relative_to_path(line, {0.5, 0}, -M_PI, 0.5, 0.1).heading_error_rad, M_PI, 1e-12);  // (-pi, pi]
  EXPECT_NEAR(relative_to_path(line, {2, 0}, 0, 5.0, 0.1).to_go_m, 0.0, 1e-12);  // reached clamped to the length
  // Reversed travel: left of -x is -y.
  const PathIndex back(Path{"back", {{1.0, 0.0}, {0.0, 0.0}}});
  r = relative_to_path(back, {0.3, 0.02}, M_PI - 0.05, 0.7, 0.1);
  EXPECT_NEAR(r.lateral_offset_m, -0.02, 1e-12);
  EXPECT_NEAR(r.heading_error_rad, -0.05, 1e-12);
  EXPECT_NEAR(r.to_go_m, 0.3, 1e-12);
  // On the hairpin's way back, 4 cm above the outbound branch: the branch being followed
  // (around the arc length reached) is the one 6 cm away, and the TCP is to its left.
  const PathIndex hairpin(kHairpin);
  r = relative_to_path(hairpin, {0.5, 0.04}, M_PI, 1.6, 0.1);
  EXPECT_NEAR(r.lateral_offset_m, 0.06, 1e-12);
  EXPECT_NEAR(r.heading_error_rad, 0.0, 1e-12);
  EXPECT_NEAR(r.progress, 1.6 / 2.1, 1e-12);
}

TEST(PathGeometry, PointAtArcLength) {
  const PathIndex index(kCorner);
  EXPECT_NEAR((index.point_at(1.3) - Eigen::Vector2d(1.0, 0.3)).norm(), 0.0, 1e-15);
  EXPECT_EQ(index.tangent_at(1.3), Eigen::Vector2d(0.0, 1.0));
  EXPECT_EQ(index.point_at(-1.0), Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(index.point_at(5.0), Eigen::Vector2d(1.0, 1.0));
  EXPECT_EQ(index.segment_count(), 2u);
  EXPECT_THROW(PathIndex(Path{"one", {{0, 0}}}), std::invalid_argument);
}

TEST(PathGeometry, AgreesWithDenseSamplingOnTheTrainingPath) {
  const Path path = builtin_training_path();
  const PathIndex index(path);
  // The polyline densely sampled: 50 points per segment.
  std::vector<Eigen::Vector2d> dense;
  for (std::size_t i = 0; i + 1 < path.waypoints_m.size(); ++i) {
    for (int k = 0; k < 50; ++k) {
      dense.push_back(path.waypoints_m[i] + (k / 50.0) * (path.waypoints_m[i + 1] - path.waypoints_m[i]));
    }
  }
  dense.push_back(path.waypoints_m.back());
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> x(-0.5, 0.5), y(-0.42, 0.42);
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector2d q(x(rng), y(rng));
    double best = INFINITY;
    for (const auto& d : dense) best = std::min(best, (d - q).norm());
    const PathProjection p = index.project(q);
    EXPECT_LE(p.distance_m, best + 1e-12);
    EXPECT_GE(p.distance_m, best - 0.0003);  // dense samples are <= 0.3 mm apart
    EXPECT_NEAR((p.closest_point_m - q).norm(), p.distance_m, 1e-12);
    EXPECT_NEAR((index.point_at(p.arc_length_m) - p.closest_point_m).norm(), 0.0, 1e-12);
    // An unlimited window is the global projection.
    EXPECT_EQ(index.project_near(q, 1.0, INFINITY).distance_m, p.distance_m);
  }
}

}  // namespace
}  // namespace vpf::task
