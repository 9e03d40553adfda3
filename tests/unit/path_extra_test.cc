// The test paths beyond the paper: valid vpf paths (spacing, workbench area), the shapes
// they claim (turning back on themselves, the smallest radius), and built-in by name.
#include <gtest/gtest.h>

#include <cmath>

#include "task/path/builtin_paths.h"
#include "task/path/extra_paths.h"
#include "task/path/path_geometry.h"
#include "task/path/path_validation.h"

namespace vpf::task {
namespace {

// Sum of heading changes along the path (rad, signed) and the tightest turn radius.
struct Turning {
  double total_rad = 0, min_radius_m = 1e9;
};
Turning turning(const Path& p) {
  Turning t;
  const auto& w = p.waypoints_m;
  for (size_t i = 1; i + 1 < w.size(); ++i) {
    const Eigen::Vector2d a = w[i] - w[i - 1], b = w[i + 1] - w[i];
    const double turn = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    t.total_rad += turn;
    if (std::abs(turn) > 1e-6) t.min_radius_m = std::min(t.min_radius_m, 0.5 * (a.norm() + b.norm()) / std::abs(turn));
  }
  return t;
}

TEST(ExtraPaths, AreValidPathsOnTheWorkbench) {
  for (const std::string& name : extra_path_names()) {
    const Path p = builtin_path(name);
    EXPECT_NO_THROW(validate_path(p, PathLimits{}, name)) << name;
    for (size_t i = 1; i < p.waypoints_m.size(); ++i)
      EXPECT_NEAR((p.waypoints_m[i] - p.waypoints_m[i - 1]).norm(), kExtraPathSpacingM, 0.0015) << name << " " << i;
    EXPECT_GT(path_length_m(p), 1.0) << name;
  }
}

TEST(ExtraPaths, HaveTheShapesTheyClaim) {
  const Turning u = turning(builtin_path("uturn"));
  EXPECT_NEAR(u.total_rad, -M_PI, 0.05);  // three U-turns: right, left, right
  EXPECT_NEAR(u.min_radius_m, 0.05, 0.005);
  const Turning s = turning(builtin_path("spiral"));
  EXPECT_GT(s.total_rad, 1.9 * M_PI);  // a full turn, counter-clockwise
  EXPECT_NEAR(s.min_radius_m, 0.17, 0.02);
  const Turning a = turning(builtin_path("sarcs"));
  EXPECT_NEAR(a.total_rad, -M_PI, 0.15);  // five alternating semicircles (ends: half a step unseen)
  EXPECT_NEAR(a.min_radius_m, 0.05, 0.005);
  const Turning c = turning(builtin_path("corners"));
  EXPECT_NEAR(c.min_radius_m, 0.03, 0.004);
}

TEST(ExtraPaths, UnknownNameListsTheValidOnes) {
  try {
    builtin_path("zigzag");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("uturn, spiral, sarcs, corners"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vpf::task
