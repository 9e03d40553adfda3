// Actions become TCP motion: frames, speed limit, heading.
#include "sim_publisher/env/tcp_motion.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace vpf::sim {
namespace {

TEST(TcpMotion, CameraFrameAtPaperYawIsTheWorkbenchFrame) {
  const Eigen::Vector2d step(0.01, 0.02);
  EXPECT_TRUE(task::camera_to_workbench(step, M_PI / 2).isApprox(step, 1e-12));
}

TEST(TcpMotion, ForwardInTheCameraFrameIsTheHeading) {
  const double yaw = 0.3;
  const Eigen::Vector2d forward = task::camera_to_workbench({0.0, 0.01}, yaw);
  EXPECT_NEAR(forward.x(), 0.01 * std::cos(yaw), 1e-12);
  EXPECT_NEAR(forward.y(), 0.01 * std::sin(yaw), 1e-12);
  const Eigen::Vector2d back = task::workbench_to_camera(forward, yaw);
  EXPECT_NEAR(back.x(), 0.0, 1e-12);
  EXPECT_NEAR(back.y(), 0.01, 1e-12);
}

TEST(TcpMotion, SpeedLimitShortensKeepingDirection) {
  const Eigen::Vector2d limited = limit_step({0.3, 0.4}, 0.05);
  EXPECT_NEAR(limited.norm(), 0.05, 1e-12);
  EXPECT_NEAR(limited.x() / limited.y(), 0.75, 1e-12);
  EXPECT_TRUE(limit_step({0.01, 0.0}, 0.05).isApprox(Eigen::Vector2d(0.01, 0.0)));
}

TEST(TcpMotion, FollowTurnsTowardTravelWithinTheTurnLimit) {
  const MotionLimits limits{0.032, 0.2};
  PlanarPose pose{0, 0, 0};
  pose = advance(pose, {0.0, 0.01}, 0.0, HeadingMode::follow, limits);  // wants +90 degrees
  EXPECT_NEAR(pose.yaw_rad, 0.2, 1e-12);
  EXPECT_NEAR(pose.y_m, 0.01, 1e-12);
  const PlanarPose fixed = advance({0, 0, 1.0}, {0.0, 0.01}, 0.5, HeadingMode::fixed, limits);
  EXPECT_DOUBLE_EQ(fixed.yaw_rad, 1.0);
  const PlanarPose turned = advance({0, 0, 1.0}, {0.0, 0.0}, 0.1, HeadingMode::action, limits);
  EXPECT_NEAR(turned.yaw_rad, 1.1, 1e-12);
}

TEST(TcpMotion, YawStaysContinuousAcrossPi) {
  const MotionLimits limits{0.032, 1.0};
  // Heading +179 deg, travel toward -179 deg: a 2 degree turn, not 358.
  const double yaw = M_PI - 0.0175;
  const PlanarPose pose =
      advance({0, 0, yaw}, {std::cos(-M_PI + 0.0175), std::sin(-M_PI + 0.0175)}, 0.0, HeadingMode::follow, limits);
  EXPECT_NEAR(pose.yaw_rad, M_PI + 0.0175, 1e-9);
}

}  // namespace
}  // namespace vpf::sim

namespace vpf::sim {
namespace {

TEST(StartJitter, MovesAcrossThePathWithinItsRangeRepeatablyPerSeed) {
  const PlanarPose on_path{0.1, -0.2, 0.3};
  // No jitter: the waypoint itself.
  const PlanarPose same = jittered_start(on_path, 0.0, StartJitter{}, 7);
  EXPECT_EQ(same.x_m, 0.1);
  EXPECT_EQ(same.y_m, -0.2);
  EXPECT_EQ(same.yaw_rad, 0.3);
  // Path heading 0 (along +x): the offset is along +-y only, within +-5 mm; yaw within +-0.1.
  const StartJitter jitter{0.005, 0.1};
  double spread = 0;
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    const PlanarPose p = jittered_start(on_path, 0.0, jitter, seed);
    EXPECT_NEAR(p.x_m, 0.1, 1e-15);
    EXPECT_LE(std::abs(p.y_m + 0.2), 0.005);
    EXPECT_LE(std::abs(p.yaw_rad - 0.3), 0.1);
    spread = std::max(spread, std::abs(p.y_m + 0.2));
    const PlanarPose again = jittered_start(on_path, 0.0, jitter, seed);
    EXPECT_EQ(again.y_m, p.y_m);  // the seed alone decides
  }
  EXPECT_GT(spread, 0.004);  // the range is used
  EXPECT_NE(jittered_start(on_path, 0.0, jitter, 1).y_m, jittered_start(on_path, 0.0, jitter, 2).y_m);
  // Heading pi/2 (along +y): the left normal is -x.
  const PlanarPose turned = jittered_start(on_path, M_PI / 2, StartJitter{0.005, 0}, 3);
  EXPECT_NEAR(turned.y_m, -0.2, 1e-15);
  EXPECT_NE(turned.x_m, 0.1);
}

}  // namespace
}  // namespace vpf::sim
