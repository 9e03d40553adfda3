// Resampling and CHOLMOD smoothing of paths.
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "task/path/path_geometry.h"
#include "task/path/path_smoothing.h"

namespace vpf::task {
namespace {

// Sum of squared second differences: the curvature term the smoother penalises.
double roughness(const Path& path) {
  const auto& w = path.waypoints_m;
  double sum = 0.0;
  for (std::size_t i = 1; i + 1 < w.size(); ++i) sum += (w[i - 1] - 2.0 * w[i] + w[i + 1]).squaredNorm();
  return sum;
}

Path noisy_sine(std::size_t n, double noise_m, unsigned seed, std::vector<Eigen::Vector2d>* clean) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_m);
  Path path{"noisy", {}};
  for (std::size_t i = 0; i < n; ++i) {
    const double x = -0.4 + 0.8 * static_cast<double>(i) / static_cast<double>(n - 1);
    const Eigen::Vector2d p(x, 0.1 * std::sin(8.0 * x));
    if (clean != nullptr) clean->push_back(p);
    path.waypoints_m.push_back(p + Eigen::Vector2d(noise(rng), noise(rng)));
  }
  return path;
}

TEST(ResamplePath, StraightLineGetsEqualSpacing) {
  const Path uneven{"line", {{0.0, 0.0}, {0.013, 0.0}, {0.2, 0.0}, {0.21, 0.0}, {0.3, 0.0}}};
  const Path out = resample_path(uneven, 0.01);
  EXPECT_EQ(out.name, "line");
  ASSERT_EQ(out.waypoints_m.size(), 31u);
  for (std::size_t i = 0; i < out.waypoints_m.size(); ++i) {
    EXPECT_NEAR(out.waypoints_m[i].x(), 0.01 * static_cast<double>(i), 1e-12);
    EXPECT_EQ(out.waypoints_m[i].y(), 0.0);
  }
  EXPECT_EQ(out.waypoints_m.back(), Eigen::Vector2d(0.3, 0.0));
}

TEST(ResamplePath, EqualArcLengthAroundACornerAndEndsKept) {
  const Path corner{"L", {{0.0, 0.0}, {0.105, 0.0}, {0.105, 0.2}}};
  const Path out = resample_path(corner, 0.02);
  const double length = path_length_m(corner);  // 0.305 m -> 15 steps of 0.020333 m
  ASSERT_EQ(out.waypoints_m.size(), 16u);
  EXPECT_EQ(out.waypoints_m.front(), corner.waypoints_m.front());
  EXPECT_EQ(out.waypoints_m.back(), corner.waypoints_m.back());
  const PathIndex index(corner);
  for (std::size_t i = 0; i < out.waypoints_m.size(); ++i) {
    const PathProjection p = index.project(out.waypoints_m[i]);
    EXPECT_LT(p.distance_m, 1e-12);  // on the old polyline
    EXPECT_NEAR(p.arc_length_m, length * static_cast<double>(i) / 15.0, 1e-12);
  }
}

TEST(ResamplePath, DegenerateInputs) {
  EXPECT_THROW(resample_path(Path{}, 0.0), std::invalid_argument);
  EXPECT_THROW(resample_path(Path{}, NAN), std::invalid_argument);
  EXPECT_TRUE(resample_path(Path{}, 0.01).waypoints_m.empty());
  EXPECT_EQ(resample_path(Path{"p", {{0.1, 0.1}, {0.1, 0.1}}}, 0.01).waypoints_m.size(), 1u);
  // Shorter than one spacing: just the two ends.
  EXPECT_EQ(resample_path(Path{"p", {{0, 0}, {0.004, 0}}}, 0.01).waypoints_m.size(), 2u);
}

TEST(SmoothPath, ReducesCurvatureOfANoisyLineAndKeepsEnds) {
  std::vector<Eigen::Vector2d> clean;
  const Path noisy = noisy_sine(400, 0.002, 3, &clean);
  const Path smooth = smooth_path(noisy, 20.0);
  ASSERT_EQ(smooth.waypoints_m.size(), noisy.waypoints_m.size());
  EXPECT_EQ(smooth.waypoints_m.front(), noisy.waypoints_m.front());
  EXPECT_EQ(smooth.waypoints_m.back(), noisy.waypoints_m.back());
  EXPECT_LT(roughness(smooth), 0.01 * roughness(noisy));
  // ... and lands closer to the line the noise was added to.
  double error_noisy = 0.0, error_smooth = 0.0;
  for (std::size_t i = 1; i + 1 < clean.size(); ++i) {
    error_noisy += (noisy.waypoints_m[i] - clean[i]).squaredNorm();
    error_smooth += (smooth.waypoints_m[i] - clean[i]).squaredNorm();
  }
  EXPECT_LT(error_smooth, 0.5 * error_noisy);
}

TEST(SmoothPath, MatchesADenseLeastSquaresSolve) {
  // The same objective written as one stacked least-squares problem, rows [I; sqrt(weight) D]
  // over the interior unknowns with the end points moved to the right side, solved densely
  // by Eigen (LDLT of A'A; Eigen's QR and SVD trip a GCC 12 false -Wmaybe-uninitialized).
  const Path noisy = noisy_sine(12, 0.01, 11, nullptr);
  const double weight = 3.7;
  const int n = 12, m = n - 2;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m + (n - 2), m);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(m + (n - 2), 2);
  for (int u = 0; u < m; ++u) {
    a(u, u) = 1.0;
    b.row(u) = noisy.waypoints_m[static_cast<std::size_t>(u + 1)].transpose();
  }
  const double root = std::sqrt(weight);
  const double stencil[3] = {1.0, -2.0, 1.0};
  for (int r = 0; r + 2 < n; ++r) {
    for (int k = 0; k < 3; ++k) {
      const int i = r + k;
      if (i == 0 || i == n - 1) {
        b.row(m + r) -= root * stencil[k] * noisy.waypoints_m[static_cast<std::size_t>(i)].transpose();
      } else {
        a(m + r, i - 1) += root * stencil[k];
      }
    }
  }
  const Eigen::MatrixXd dense = (a.transpose() * a).ldlt().solve(a.transpose() * b);
  const Path smooth = smooth_path(noisy, weight);
  for (int u = 0; u < m; ++u) {
    EXPECT_NEAR(smooth.waypoints_m[static_cast<std::size_t>(u + 1)].x(), dense(u, 0), 1e-12);
    EXPECT_NEAR(smooth.waypoints_m[static_cast<std::size_t>(u + 1)].y(), dense(u, 1), 1e-12);
  }
}

TEST(SmoothPath, LeavesEvenlySpacedStraightLinesAlone) {
  Path line{"line", {}};
  for (int i = 0; i <= 50; ++i) line.waypoints_m.emplace_back(0.01 * i - 0.25, 0.004 * i);
  const Path smooth = smooth_path(line, 1000.0);
  for (std::size_t i = 0; i < line.waypoints_m.size(); ++i) {
    EXPECT_NEAR((smooth.waypoints_m[i] - line.waypoints_m[i]).norm(), 0.0, 1e-12);
  }
}

TEST(SmoothPath, TrivialCasesAndBadWeights) {
  const Path two{"two", {{0, 0}, {0.01, 0.02}}};
  EXPECT_EQ(smooth_path(two, 5.0).waypoints_m, two.waypoints_m);
  const Path noisy = noisy_sine(30, 0.002, 5, nullptr);
  EXPECT_EQ(smooth_path(noisy, 0.0).waypoints_m, noisy.waypoints_m);
  // One unknown: (1 + 4 w) p_1 = w_1 + 2 w (w_0 + w_2), here with w = 1.
  const Eigen::Vector2d middle = smooth_path(Path{"three", {{0, 0}, {0.01, 0.01}, {0.02, 0}}}, 1.0).waypoints_m[1];
  EXPECT_NEAR(middle.x(), 0.01, 1e-15);
  EXPECT_NEAR(middle.y(), 0.002, 1e-15);
  EXPECT_THROW(smooth_path(noisy, -1.0), std::invalid_argument);
  EXPECT_THROW(smooth_path(noisy, INFINITY), std::invalid_argument);
  EXPECT_THROW(smooth_path(noisy, NAN), std::invalid_argument);
}

TEST(SmoothPath, HandlesTwentyThousandPoints) {
  const Path noisy = noisy_sine(20000, 0.002, 1, nullptr);
  const Path smooth = smooth_path(noisy, 10.0);
  ASSERT_EQ(smooth.waypoints_m.size(), 20000u);
  EXPECT_EQ(smooth.waypoints_m.front(), noisy.waypoints_m.front());
  EXPECT_EQ(smooth.waypoints_m.back(), noisy.waypoints_m.back());
}

}  // namespace
}  // namespace vpf::task
