// The camera side of realism: mount offset and rotation, exposure sample times, the motion
// that decides whether to blur, and the lighting drift's range, against hand values.
#include "sim_publisher/env/camera_effects.h"

#include <cmath>

#include <gtest/gtest.h>

namespace vpf::sim {
namespace {

TEST(CameraMount, OffsetTurnsWithTheTcp) {
  const CameraMount mount{0.002, 0.001, 0.0175};
  // yaw pi/2: image right = +x, image up = +y
  const PlanarPose a = camera_pose({1.0, 2.0, M_PI / 2}, mount);
  EXPECT_NEAR(a.x_m, 1.002, 1e-12);
  EXPECT_NEAR(a.y_m, 2.001, 1e-12);
  EXPECT_NEAR(a.yaw_rad, M_PI / 2 + 0.0175, 1e-12);
  // yaw 0: image up = +x, image right = -y
  const PlanarPose b = camera_pose({1.0, 2.0, 0.0}, mount);
  EXPECT_NEAR(b.x_m, 1.001, 1e-12);
  EXPECT_NEAR(b.y_m, 1.998, 1e-12);
  EXPECT_NEAR(b.yaw_rad, 0.0175, 1e-12);
}

TEST(CameraMount, JitterStaysInItsRangeAndFollowsTheSeed) {
  RealismProfile p;
  p.mount_x_m = 0.001;
  p.mount_jitter_m = 0.0005;
  p.mount_jitter_rad = 0.01;
  for (uint32_t seed = 0; seed < 200; ++seed) {
    std::mt19937 rng(seed);
    const CameraMount m = draw_mount(p, rng);
    EXPECT_GE(m.x_m, 0.0005);
    EXPECT_LE(m.x_m, 0.0015);
    EXPECT_LE(std::abs(m.y_m), 0.0005);
    EXPECT_LE(std::abs(m.yaw_rad), 0.01);
  }
  std::mt19937 a(7), b(7), c(8);
  EXPECT_EQ(draw_mount(p, a).x_m, draw_mount(p, b).x_m);
  EXPECT_NE(draw_mount(p, a).x_m, draw_mount(p, c).x_m);
}

TEST(Lighting, SinusoidByHand) {
  const Lighting l{1.2, 0.1, 4.0, 0.0};
  EXPECT_NEAR(l.gain_at(0.0), 1.2, 1e-12);
  EXPECT_NEAR(l.gain_at(1.0), 1.32, 1e-12);  // quarter period: 1.2 x 1.1
  EXPECT_NEAR(l.gain_at(3.0), 1.08, 1e-12);
  EXPECT_NEAR(l.min_gain(), 1.08, 1e-12);
  EXPECT_NEAR(l.max_gain(), 1.32, 1e-12);
}

TEST(Lighting, DrawnGainStaysInTheProfilesRange) {
  RealismProfile p;
  p.light_drift = 0.05;
  p.light_jitter = 0.1;
  p.light_period_s = 20;
  double lowest = 10, highest = 0;
  for (uint32_t seed = 0; seed < 100; ++seed) {
    std::mt19937 rng(seed);
    const Lighting l = draw_lighting(p, 1.0, rng);
    EXPECT_GE(l.base_gain, 0.9);
    EXPECT_LE(l.base_gain, 1.1);
    for (double t = 0; t < 40; t += 0.5) {
      lowest = std::min(lowest, l.gain_at(t));
      highest = std::max(highest, l.gain_at(t));
      EXPECT_GE(l.gain_at(t), l.min_gain() - 1e-12);
      EXPECT_LE(l.gain_at(t), l.max_gain() + 1e-12);
    }
  }
  EXPECT_GE(lowest, 0.9 * 0.95 - 1e-12);
  EXPECT_LE(highest, 1.1 * 1.05 + 1e-12);
  EXPECT_LT(lowest, 0.9);  // the range is used, not just allowed
  EXPECT_GT(highest, 1.1);
}

TEST(Exposure, SampleTimesAreCellCentres) {
  const std::vector<double> t = exposure_times(1.0, 0.008, 4);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_NEAR(t[0], 0.997, 1e-12);
  EXPECT_NEAR(t[1], 0.999, 1e-12);
  EXPECT_NEAR(t[2], 1.001, 1e-12);
  EXPECT_NEAR(t[3], 1.003, 1e-12);
  EXPECT_EQ(exposure_times(1.0, 0.0, 4), std::vector<double>{1.0});
  EXPECT_EQ(exposure_times(1.0, 0.008, 1), std::vector<double>{1.0});
}

TEST(Exposure, MotionInPixels) {
  CameraConfig camera;  // 96 mm over 64 px: 1.5 mm per pixel
  EXPECT_NEAR(motion_px({0, 0, 0}, {0.00045, 0, 0}, camera), 0.3, 1e-12);
  // 0.01 rad moves the image corner (45.25 px from the centre) by 0.4525 px
  EXPECT_NEAR(motion_px({0, 0, 0}, {0, 0, 0.01}, camera), 0.64 / std::sqrt(2.0), 1e-12);
}

}  // namespace
}  // namespace vpf::sim
