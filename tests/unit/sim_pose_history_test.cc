// The measured-pose history that delays the image: linear interpolation between RSI
// cycles, rest before the first pose, the newest after the last, a bounded length.
#include "sim_publisher/env/pose_history.h"

#include <gtest/gtest.h>

namespace vpf::sim {
namespace {

void expect_pose(const PlanarPose& p, double x, double y, double yaw) {
  EXPECT_NEAR(p.x_m, x, 1e-15);
  EXPECT_NEAR(p.y_m, y, 1e-15);
  EXPECT_NEAR(p.yaw_rad, yaw, 1e-15);
}

TEST(PoseHistory, InterpolatesBetweenCycles) {
  PoseHistory history;
  history.reset(0.0, {0, 0, 0});
  history.push(0.004, {0.004, 0, 0.1});
  history.push(0.008, {0.012, 0.002, 0.2});
  expect_pose(history.at(0.002), 0.002, 0, 0.05);
  expect_pose(history.at(0.006), 0.008, 0.001, 0.15);
  expect_pose(history.at(0.007), 0.010, 0.0015, 0.175);
  expect_pose(history.at(0.004), 0.004, 0, 0.1);
}

TEST(PoseHistory, RestBeforeTheStartAndNewestAfterTheEnd) {
  PoseHistory history;
  history.reset(0.0, {1, 2, 3});
  expect_pose(history.at(-0.03), 1, 2, 3);  // a delay reaching back before the episode: at rest
  history.push(0.032, {1.01, 2, 3});
  expect_pose(history.at(0.05), 1.01, 2, 3);
}

TEST(PoseHistory, YawIsInterpolatedUnwrapped) {
  PoseHistory history;
  history.reset(0.0, {0, 0, 3.1});
  history.push(0.004, {0, 0, 3.3});  // beyond pi: continuous yaw, not a jump to -pi
  expect_pose(history.at(0.002), 0, 0, 3.2);
}

TEST(PoseHistory, KeepsOnlyItsSpanButStillInterpolatesAtItsEdge) {
  PoseHistory history(0.04);
  history.reset(0.0, {0, 0, 0});
  for (int k = 1; k <= 1000; ++k) history.push(0.004 * k, {0.001 * k, 0, 0});
  EXPECT_LE(history.size(), 13u);  // 40 ms of 4 ms cycles, plus the edge
  expect_pose(history.at(4.0 - 0.04), 0.99, 0, 0);
  expect_pose(history.at(4.0 - 0.038), 0.9905, 0, 0);
}

TEST(PoseHistory, TimeMustIncrease) {
  PoseHistory history;
  history.reset(0.0, {0, 0, 0});
  EXPECT_THROW(history.push(0.0, {0, 0, 0}), std::logic_error);
  EXPECT_THROW(PoseHistory().at(0.0), std::logic_error);
}

}  // namespace
}  // namespace vpf::sim
