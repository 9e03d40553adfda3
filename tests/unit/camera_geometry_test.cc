// Camera geometry: the pose convention (image up = (cos yaw, sin yaw), image right =
// (sin yaw, −cos yaw)), the projection and its inverse, footprint from height and field of
// view, and the checks on camera settings.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "sim_publisher/camera/tcp_camera.h"
#include "sim_publisher/camera/workbench.h"

namespace vpf::sim {
namespace {

constexpr double kPi = std::numbers::pi;
const CameraConfig kConfig{};
const double kPxPerM = kConfig.resolution_px / kConfig.footprint_m;  // 666.7 px/m

TEST(CameraGeometry, ProjectionFollowsTheConventionAndInverts) {
  const Eigen::Vector2d p = workbench_to_image_px({0.01, 0.0}, 0.0, 0.0, kPi / 2, kConfig);
  EXPECT_NEAR(p.x(), 31.5 + 0.01 * kPxPerM, 1e-9);
  EXPECT_NEAR(p.y(), 31.5, 1e-9);
  const Eigen::Vector2d q = workbench_to_image_px({0.01, 0.0}, 0.0, 0.0, 0.0, kConfig);
  EXPECT_NEAR(q.x(), 31.5, 1e-9);
  EXPECT_NEAR(q.y(), 31.5 - 0.01 * kPxPerM, 1e-9);
  const Eigen::Vector2d back = image_px_to_workbench({3.0, 50.0}, 0.1, -0.2, 0.7, kConfig);
  EXPECT_TRUE(workbench_to_image_px(back, 0.1, -0.2, 0.7, kConfig).isApprox(Eigen::Vector2d{3.0, 50.0}, 1e-12));
  EXPECT_NEAR(footprint_for(0.2, 27.0 * kPi / 180.0), 0.096, 1e-4);
  EXPECT_THROW(footprint_for(0.2, kPi), std::invalid_argument);
  EXPECT_THROW(footprint_for(-1.0, 0.5), std::invalid_argument);
}

TEST(CameraGeometry, BadConfigsAreRejected) {
  const WorkbenchTexture texture = draw_workbench(task::Path{"line", {{0.0, -0.1}, {0.0, 0.1}}}, WorkbenchStyle{});
  for (auto change : {+[](CameraConfig& c) { c.footprint_m = 0; }, +[](CameraConfig& c) { c.resolution_px = 0; },
                      +[](CameraConfig& c) { c.supersample = 0; }, +[](CameraConfig& c) { c.noise_sd = -1; },
                      +[](CameraConfig& c) { c.brightness_gain = -0.1; }}) {
    CameraConfig config = kConfig;
    change(config);
    EXPECT_THROW(TcpCamera(texture, config), std::invalid_argument);
  }
  EXPECT_THROW(TcpCamera(WorkbenchTexture{}, kConfig), std::invalid_argument);
  const TcpCamera camera(texture, kConfig);
  std::vector<uint8_t> frame(camera.frame_bytes());
  EXPECT_THROW(camera.render(std::nan(""), 0.0, 0.0, frame.data()), std::invalid_argument);
  EXPECT_THROW(camera.render(0.0, 0.0, 0.0, nullptr), std::invalid_argument);
}

TEST(CameraGeometry, UpAndRightAreARightHandedViewFromAbove) {
  for (double yaw : {0.0, 0.5, kPi / 2, -2.0}) {
    const Eigen::Vector2d up = task::image_up(yaw), right = task::image_right(yaw);
    EXPECT_NEAR(up.norm(), 1.0, 1e-12);
    EXPECT_NEAR(up.dot(right), 0.0, 1e-12);
    // right × up = +z: turning from image right to image up is counter-clockwise seen from
    // above, as from x to y, so the image is not mirrored.
    EXPECT_NEAR(right.x() * up.y() - right.y() * up.x(), 1.0, 1e-12);
  }
  EXPECT_TRUE(task::image_up(kPi / 2).isApprox(Eigen::Vector2d{0, 1}, 1e-12));
  EXPECT_TRUE(task::image_right(kPi / 2).isApprox(Eigen::Vector2d{1, 0}, 1e-12));
}

}  // namespace
}  // namespace vpf::sim
