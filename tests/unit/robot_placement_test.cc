// The default placements: home is tool-down over the bench centre, and every point of the
// declared area is reachable tool-down at every yaw (the IRB 4600: the whole 1.0 × 0.84 m
// bench), both from the far-point seed and straight from home.

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sim_publisher/robot/placement.h"

namespace vpf::sim {
namespace {

constexpr double kPi = std::numbers::pi;

class Placement : public testing::TestWithParam<std::string> {
 protected:
  RobotModel model_ = load_robot_model(robot_urdf_path(GetParam()));
  RobotPlacement placement_ = default_placement(GetParam());
};

TEST_P(Placement, HomeIsToolDownOverTheBenchCentre) {
  const Eigen::Isometry3d tcp = tcp_in_workbench(model_, placement_, placement_.home_q);
  const Eigen::Isometry3d expected = tool_down_pose(0, 0, placement_.tool_height_m, kPi / 2);
  EXPECT_LT((tcp.translation() - expected.translation()).norm(), 1e-6);
  EXPECT_TRUE(tcp.linear().isApprox(expected.linear(), 1e-6));
  EXPECT_GE(placement_.tool_height_m, 0.10);
  EXPECT_LE(placement_.tool_height_m, 0.25);
}

// Grid of 11 × 9 points over the declared area, yaw in 30° steps.
TEST_P(Placement, DeclaredAreaIsReachableAtEveryYaw) {
  const Eigen::Vector2d half = placement_.reachable_half_extent_m;
  int checked = 0;
  for (int ix = 0; ix <= 10; ++ix) {
    for (int iy = 0; iy <= 8; ++iy) {
      const double x = -half.x() + 2 * half.x() * ix / 10.0;
      const double y = -half.y() + 2 * half.y() * iy / 8.0;
      for (int k = 0; k < 12; ++k) {
        const double yaw = -kPi + k * kPi / 6;
        const JointVector seed = ik_seed_for(model_, placement_, x, y, yaw);
        const IkResult far = solve_tool_down(model_, placement_, x, y, yaw, seed);
        ASSERT_TRUE(far.converged) << x << ", " << y << " yaw " << yaw;
        const IkResult from_home = solve_tool_down(model_, placement_, x, y, yaw, placement_.home_q);
        ASSERT_TRUE(from_home.converged) << "from home: " << x << ", " << y << " yaw " << yaw;
        const Eigen::Isometry3d tcp = tcp_in_workbench(model_, placement_, far.q);
        EXPECT_LT((tcp.translation() - Eigen::Vector3d(x, y, placement_.tool_height_m)).norm(), 1e-5);
        EXPECT_NEAR(std::remainder(tool_yaw_rad(tcp) - yaw, 2 * kPi), 0.0, 1e-4);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 11 * 9 * 12);
}

TEST_P(Placement, SeedKeepsHomesElbowAndWristBranch) {
  // Elbow up and wrist bent the same way as at home, anywhere on the declared area.
  const Eigen::Vector2d half = placement_.reachable_half_extent_m;
  for (double x : {-half.x(), 0.0, half.x()}) {
    for (double y : {-half.y(), half.y()}) {
      const IkResult r = solve_tool_down(model_, placement_, x, y, 0.3, ik_seed_for(model_, placement_, x, y, 0.3));
      ASSERT_TRUE(r.converged);
      EXPECT_GT(r.q[4] * placement_.home_q[4], 0.0) << "A5 changed sign at " << x << ", " << y;
      EXPECT_LT(std::abs(r.q[3] - placement_.home_q[3]), 0.3) << "A4 turned at " << x << ", " << y;
    }
  }
}

TEST_P(Placement, ReachableAgreesWithTheDeclaredArea) {
  const Eigen::Vector2d half = placement_.reachable_half_extent_m;
  EXPECT_TRUE(reachable(model_, placement_, half.x(), half.y(), 1.0, placement_.home_q));
  EXPECT_TRUE(reachable(model_, placement_, -half.x(), -half.y(), -2.0, placement_.home_q));
  EXPECT_FALSE(reachable(model_, placement_, 0.0, 3.0, 0.0, placement_.home_q));  // 3 m away
}

INSTANTIATE_TEST_SUITE_P(BothRobots, Placement, testing::Values("irb4600", "kr6r900"));

TEST(DefaultPlacement, Irb4600CoversTheWholeBench) {
  const RobotPlacement p = default_placement("irb4600");
  EXPECT_GE(p.reachable_half_extent_m.x(), 0.50);
  EXPECT_GE(p.reachable_half_extent_m.y(), 0.42);
}

TEST(DefaultPlacement, Kr6r900CoversTheFullWidthButCannotReachTheFarCorners) {
  const RobotModel model = load_robot_model(robot_urdf_path("kr6r900"));
  const RobotPlacement p = default_placement("kr6r900");
  EXPECT_GE(p.reachable_half_extent_m.x(), 0.50);
  EXPECT_GE(p.reachable_half_extent_m.y(), 0.20);
  EXPECT_FALSE(reachable(model, p, 0.5, 0.42, 0.0, p.home_q));  // out of its 901.5 mm reach
}

TEST(DefaultPlacement, UnknownRobotThrows) { EXPECT_THROW(default_placement("ur5"), std::runtime_error); }

}  // namespace
}  // namespace vpf::sim
