#include "task/path/generated_paths.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "task/path/curve_builder.h"
#include "task/path/path_geometry.h"

namespace vpf::task {
namespace {

constexpr double kHalfWidthM = 0.42, kHalfHeightM = 0.34;
constexpr double kMinSeparationM = 0.08;  // from stretches left long ago
constexpr double kRecentM = 0.15;         // ... "long ago": this much path before the tip
constexpr int kTriesPerPiece = 60;
constexpr double kCornerRadiusM = 0.008;
// The camera turns with the path, and so does the wrist (A6): a path that keeps turning one
// way winds A6 to its limit (the spiral's known limit). Net turning stays within this.
constexpr double kMaxWindingRad = 150 * M_PI / 180;

// Uniform in [lo, hi) from the raw generator, identical on every standard library
// (std::uniform_real_distribution is not specified bit for bit).
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
}

// 2 mm in from the limits: the final resampling moves points by up to a fraction of the spacing.
bool inside_bench(const Eigen::Vector2d& p) {
  constexpr double kMarginM = 0.002;
  return std::abs(p.x()) <= kHalfWidthM - kMarginM && std::abs(p.y()) <= kHalfHeightM - kMarginM;
}

// A candidate piece is kept when its points stay on the bench and away from old stretches.
bool fits(const std::vector<Eigen::Vector2d>& candidate, const std::vector<Eigen::Vector2d>& path) {
  const size_t recent = static_cast<size_t>(kRecentM / kGeneratedSpacingM);
  const size_t old_end = path.size() > recent ? path.size() - recent : 0;
  for (const Eigen::Vector2d& p : candidate) {
    if (!inside_bench(p)) return false;
    for (size_t i = 0; i < old_end; ++i)
      if ((path[i] - p).norm() < kMinSeparationM) return false;
  }
  return true;
}

// One path: pieces drawn at random until the length goal, each kept only if it fits.
std::vector<Eigen::Vector2d> draw(std::mt19937_64& rng) {
  const double length_goal_m = uniform(rng, 1.0, 1.4);
  const Eigen::Vector2d start(uniform(rng, -0.25, 0.25), uniform(rng, -0.2, 0.2));
  const double start_heading_rad = uniform(rng, -M_PI, M_PI);
  CurveBuilder builder(start, start_heading_rad);
  std::vector<Eigen::Vector2d> points = {start};
  double length_m = 0;
  while (length_m < length_goal_m) {
    bool placed = false;
    for (int attempt = 0; attempt < kTriesPerPiece && !placed; ++attempt) {
      CurveBuilder trial = builder;
      double piece_m;
      const double kind = uniform(rng, 0, 1);
      if (kind < 0.3) {
        piece_m = uniform(rng, 0.04, 0.15);
        trial.line(piece_m);
      } else if (kind < 0.42) {  // a corner like the paper's junctions: 20-70 degrees within 1 cm
        const double sweep_rad = uniform(rng, 20, 70) * M_PI / 180 * (uniform(rng, 0, 1) < 0.5 ? -1 : 1);
        piece_m = kCornerRadiusM * std::abs(sweep_rad);
        trial.arc(kCornerRadiusM, sweep_rad).line(0.04);  // and away from it, so corners never touch
        piece_m += 0.04;
      } else {
        const double radius_m = uniform(rng, 0.05, 0.30);
        const double sweep_rad = uniform(rng, 25, 150) * M_PI / 180 * (uniform(rng, 0, 1) < 0.5 ? -1 : 1);
        piece_m = radius_m * std::abs(sweep_rad);
        trial.arc(radius_m, sweep_rad);
      }
      // The new piece's points, at the path's spacing (the first one is the current tip).
      std::vector<Eigen::Vector2d> all = trial.sample(kGeneratedSpacingM);
      const size_t first_new = std::min(all.size(), points.size());
      const std::vector<Eigen::Vector2d> candidate(all.begin() + static_cast<std::ptrdiff_t>(first_new), all.end());
      if (std::abs(trial.heading_rad() - start_heading_rad) > kMaxWindingRad || !fits(candidate, points)) continue;
      builder = trial;
      points = std::move(all);
      length_m += piece_m;
      placed = true;
    }
    if (!placed) break;  // boxed in: a shorter path is still a path
  }
  return points;
}

}  // namespace

std::optional<uint64_t> generated_path_seed(const std::string& spec, uint64_t episode_seed) {
  if (spec == "generated") return episode_seed;
  const std::string prefix = "generated:";
  if (spec.rfind(prefix, 0) != 0) return std::nullopt;
  const std::string digits = spec.substr(prefix.size());
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 19)
    throw std::invalid_argument("path '" + spec + "': expected generated:SEED with SEED a whole number");
  return std::stoull(digits);
}

Path generated_path(uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x5DEECE66Dull);
  for (;;) {  // a draw boxed in before 30 cm (rare) starts again elsewhere, from the same stream
    std::vector<Eigen::Vector2d> points = draw(rng);
    if (path_length_m(Path{"", points}) >= 0.3) return Path{"generated:" + std::to_string(seed), std::move(points)};
  }
}

}  // namespace vpf::task
