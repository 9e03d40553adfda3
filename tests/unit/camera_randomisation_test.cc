// Randomised workbenches: different per seed, identical for the same seed, and still a
// valid, followable line.
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "sim_publisher/camera/tcp_camera.h"
#include "sim_publisher/camera/workbench_randomisation.h"

namespace vpf::sim {
namespace {

const task::Path kPath{"diagonal", {{-0.3, -0.3}, {0.0, 0.0}, {0.3, 0.1}}};

WorkbenchRandomisation on() {
  WorkbenchRandomisation r;
  r.enabled = true;
  r.distractor_count = 12;
  return r;
}

bool identical(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a.reshape(1) != b.reshape(1)) == 0;
}

TEST(CameraRandomisation, DisabledIsThePlainDrawing) {
  std::mt19937 rng(1);
  const WorkbenchTexture t = randomised_workbench(kPath, WorkbenchStyle{}, WorkbenchRandomisation{}, rng);
  EXPECT_TRUE(identical(t.rgb, draw_workbench(kPath, WorkbenchStyle{}).rgb));
}

TEST(CameraRandomisation, SameSeedSameTextureOtherSeedOtherTexture) {
  std::mt19937 a(5), b(5), c(6);
  const WorkbenchTexture ta = randomised_workbench(kPath, WorkbenchStyle{}, on(), a);
  const WorkbenchTexture tb = randomised_workbench(kPath, WorkbenchStyle{}, on(), b);
  const WorkbenchTexture tc = randomised_workbench(kPath, WorkbenchStyle{}, on(), c);
  EXPECT_TRUE(identical(ta.rgb, tb.rgb));
  EXPECT_FALSE(identical(ta.rgb, tc.rgb));
  EXPECT_NE(*ta.outside_rgb, *tc.outside_rgb);  // (probability of a tie ≈ 51⁻³)
}

TEST(CameraRandomisation, StylesStayInTheirRanges) {
  const WorkbenchStyle base;
  const WorkbenchRandomisation random = on();
  std::mt19937 rng(11);
  double min_width = 1, max_width = 0;
  for (int i = 0; i < 200; ++i) {
    const WorkbenchStyle s = randomised_style(base, random, rng);
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_LE(std::abs(s.background_rgb[ch] - base.background_rgb[ch]), random.background_jitter);
      EXPECT_LE(std::abs(s.line_rgb[ch] - base.line_rgb[ch]), random.line_jitter);
    }
    min_width = std::min(min_width, s.line_width_m);
    max_width = std::max(max_width, s.line_width_m);
  }
  EXPECT_GE(min_width, random.line_width_min_m);
  EXPECT_LE(max_width, random.line_width_max_m);
  EXPECT_LT(min_width, 0.005);  // the range is actually used
  EXPECT_GT(max_width, 0.013);
}

TEST(CameraRandomisation, LineStaysVisibleThroughTheCamera) {
  const CameraConfig config;
  for (unsigned seed = 0; seed < 8; ++seed) {
    std::mt19937 rng(seed);
    const WorkbenchTexture t = randomised_workbench(kPath, WorkbenchStyle{}, on(), rng);
    ASSERT_EQ(t.rgb.type(), CV_8UC3);
    ASSERT_EQ(t.rgb.size(), cv::Size(1200, 1040));
    const TcpCamera camera(t, config);
    std::vector<uint8_t> f(camera.frame_bytes());
    camera.render(0.1, 0.1 / 3, std::atan2(0.1, 0.3), f.data());  // on the second leg, facing along it
    // Facing along the line, it runs up the middle column: much darker in green than the
    // bench 20 px to either side (line G ≤ 65, background G ≥ 128 before lighting).
    for (int row = 8; row < 56; row += 8) {
      const int centre = f[(row * 64 + 32) * 3 + 1], left = f[(row * 64 + 12) * 3 + 1],
                right = f[(row * 64 + 52) * 3 + 1];
      EXPECT_GT(left - centre, 35) << "seed " << seed << " row " << row;
      EXPECT_GT(right - centre, 35) << "seed " << seed << " row " << row;
    }
  }
}

TEST(CameraRandomisation, GrainAndLightingVaryTheBackground) {
  WorkbenchRandomisation random = on();
  random.background_jitter = random.line_jitter = 0;
  random.distractor_count = 0;
  std::mt19937 rng(3);
  const WorkbenchTexture t = randomised_workbench(task::Path{"none", {}}, WorkbenchStyle{}, random, rng);
  cv::Scalar mean, sd;
  cv::meanStdDev(t.rgb(cv::Rect(600, 500, 8, 8)), mean, sd);  // small patch: mostly grain
  EXPECT_GT(sd[1], 2.0);
  EXPECT_LT(sd[1], 8.0);
  cv::meanStdDev(t.rgb, mean, sd);  // whole bench: lighting too
  EXPECT_GT(sd[1], 4.0);
  EXPECT_NEAR(mean[1], 0x99, 0x99 * 0.2);
}

TEST(CameraRandomisation, InconsistentRangesAreRejected) {
  std::mt19937 rng(0);
  WorkbenchRandomisation r = on();
  r.line_width_min_m = 0.02;  // above the max
  EXPECT_THROW(randomised_workbench(kPath, WorkbenchStyle{}, r, rng), std::invalid_argument);
  r = on();
  r.background_jitter = -1;
  EXPECT_THROW(randomised_style(WorkbenchStyle{}, r, rng), std::invalid_argument);
}

}  // namespace
}  // namespace vpf::sim
