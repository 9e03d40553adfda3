// Sampling a chain of sub-paths into waypoints.
#include <cmath>

#include <gtest/gtest.h>

#include "task/path/path_pieces.h"

namespace vpf::task {
namespace {

TEST(PathPieces, LinesAreSampledAtEqualSpacingWithJunctionsKept) {
  PieceChain chain(Eigen::Vector2d(0.0, 0.0));
  chain.line(0.3, 0.0).line(0.0, 0.1);  // 0.4 m in 40 steps: 30 + 10
  const auto w = sample_pieces(chain.pieces(), 40);
  ASSERT_EQ(w.size(), 41u);
  for (std::size_t i = 1; i < w.size(); ++i) EXPECT_NEAR((w[i] - w[i - 1]).norm(), 0.01, 1e-12);
  EXPECT_EQ(w[30], Eigen::Vector2d(0.3, 0.0));  // the corner is a waypoint
  EXPECT_EQ(w.back(), Eigen::Vector2d(0.3, 0.1));
}

TEST(PathPieces, SineEndsExactlyOnItsBaseline) {
  const PieceCurve sine = sine_piece({0.0, 0.0}, {0.2, 0.0}, 0.05, 3);
  EXPECT_EQ(sine(1.0), Eigen::Vector2d(0.2, 0.0));
  EXPECT_NEAR(sine(1.0 / 6.0).y(), 0.05, 1e-12);  // first crest, to the left of +x = up
  // Arc length of a sine exceeds its baseline.
  EXPECT_GT(piece_length_m(sine), 0.2);
}

TEST(PathPieces, GraphPieceFollowsTheFunction) {
  const PieceCurve parabola = graph_piece(-0.1, 0.1, [](double x) { return x * x; });
  EXPECT_NEAR(parabola(0.5).x(), 0.0, 1e-15);
  EXPECT_EQ(parabola(1.0).x(), 0.1);  // the end is exact, not 0.1 by interpolation
  EXPECT_NEAR(parabola(1.0).y(), 0.01, 1e-15);
  const auto w = sample_pieces({parabola}, 20);
  for (const auto& p : w) EXPECT_NEAR(p.y(), p.x() * p.x(), 1e-15);  // points on the curve
}

TEST(PathPieces, StepsFollowLengths) {
  PieceChain chain(Eigen::Vector2d(0.0, 0.0));
  chain.line(0.1, 0.0).line(0.3, 0.0);
  const auto w = sample_pieces(chain.pieces(), 8);  // 2 + 6
  EXPECT_EQ(w[2], Eigen::Vector2d(0.1, 0.0));
}

TEST(PathPieces, RejectsGapsAndTooFewSteps) {
  const std::vector<PieceCurve> gap = {line_piece({0, 0}, {0.1, 0}), line_piece({0.2, 0}, {0.3, 0})};
  EXPECT_THROW(sample_pieces(gap, 10), std::invalid_argument);
  PieceChain chain(Eigen::Vector2d(0.0, 0.0));
  chain.line(0.1, 0.0).line(0.1, 0.0);
  EXPECT_THROW(sample_pieces(chain.pieces(), 1), std::invalid_argument);
  EXPECT_THROW(sample_pieces({}, 1), std::invalid_argument);
  EXPECT_THROW(sine_piece({0, 0}, {0, 0}, 0.1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace vpf::task
