// TcpCamera puts the workbench where the geometry says: positions, orientation per the
// yaw convention (image up = (cos yaw, sin yaw), image right = (sin yaw, −cos yaw)),
// widths, colours, gain and noise.
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "sim_publisher/camera/tcp_camera.h"
#include "sim_publisher/camera/workbench.h"

namespace vpf::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kN = 64;

using Frame = std::vector<uint8_t>;

Frame render(const TcpCamera& camera, double x, double y, double yaw, std::mt19937* rng = nullptr) {
  Frame frame(camera.frame_bytes());
  camera.render(x, y, yaw, frame.data(), rng);
  return frame;
}

// How much of pixel (col, row) is line, from its green channel (background 0x99, line 0x28).
double line_weight(const Frame& f, int col, int row) {
  const double g = f[(row * kN + col) * 3 + 1];
  return std::clamp((0x99 - g) / double(0x99 - 0x28), 0.0, 1.0);
}

// Line-weighted centroid in EDGE coordinates (pixel i spans [i, i+1], image centre = 32),
// and the total line weight.
struct Blob {
  double col_edge, row_edge, weight;
};
Blob blob(const Frame& f) {
  Blob b{0, 0, 0};
  for (int r = 0; r < kN; ++r) {
    for (int c = 0; c < kN; ++c) {
      const double w = line_weight(f, c, r);
      b.col_edge += w * (c + 0.5);
      b.row_edge += w * (r + 0.5);
      b.weight += w;
    }
  }
  b.col_edge /= b.weight;
  b.row_edge /= b.weight;
  return b;
}

task::Path straight(Eigen::Vector2d a, Eigen::Vector2d b) { return task::Path{"straight", {a, b}}; }
task::Path vertical_line(double x) { return straight({x, -0.4}, {x, 0.4}); }

const WorkbenchStyle kStyle{};
const CameraConfig kConfig{};
const double kPxPerM = kN / kConfig.footprint_m;  // 666.7 px/m, 1.5 mm/px

TEST(CameraRender, VerticalLineWithYawHalfPiIsVerticalAtGeometricColumn) {
  const TcpCamera camera(draw_workbench(vertical_line(0.01), kStyle), kConfig);
  const Frame f = render(camera, 0.0, 0.0, kPi / 2);  // image up = +y, right = +x
  const Blob b = blob(f);
  EXPECT_NEAR(b.col_edge, 32 + 0.01 * kPxPerM, 0.05);               // 38.67: +x is to the right
  EXPECT_NEAR(b.row_edge, 32, 0.05);                                // spans all rows evenly
  EXPECT_NEAR(b.weight / kN, kStyle.line_width_m * kPxPerM, 0.05);  // 5.33 px wide
  // Vertical: every row has the same centroid.
  for (int r = 0; r < kN; r += 9) {
    double sum = 0, wsum = 0;
    for (int c = 0; c < kN; ++c) {
      sum += line_weight(f, c, r) * (c + 0.5);
      wsum += line_weight(f, c, r);
    }
    EXPECT_NEAR(sum / wsum, 32 + 0.01 * kPxPerM, 0.05) << "row " << r;
  }
}

TEST(CameraRender, SameLineWithYawZeroIsHorizontalAboveCentre) {
  const TcpCamera camera(draw_workbench(vertical_line(0.01), kStyle), kConfig);
  const Blob b = blob(render(camera, 0.0, 0.0, 0.0));  // image up = +x, right = −y
  EXPECT_NEAR(b.row_edge, 32 - 0.01 * kPxPerM, 0.05);  // +x is up: the line is above centre
  EXPECT_NEAR(b.col_edge, 32, 0.05);
  EXPECT_NEAR(b.weight / kN, kStyle.line_width_m * kPxPerM, 0.05);
}

TEST(CameraRender, EveryQuarterTurnPutsTheLineWhereTheConventionSays) {
  const TcpCamera camera(draw_workbench(vertical_line(0.01), kStyle), kConfig);
  const double d = 0.01 * kPxPerM;
  struct Case {
    double yaw, col, row;
  };
  for (const Case& c :
       {Case{kPi / 2, 32 + d, 32}, Case{0, 32, 32 - d}, Case{-kPi / 2, 32 - d, 32}, Case{kPi, 32, 32 + d}}) {
    const Blob b = blob(render(camera, 0.0, 0.0, c.yaw));
    EXPECT_NEAR(b.col_edge, c.col, 0.05) << "yaw " << c.yaw;
    EXPECT_NEAR(b.row_edge, c.row, 0.05) << "yaw " << c.yaw;
  }
}

TEST(CameraRender, LineAlongXIsHorizontalAtYawHalfPiAndVerticalAtYawZero) {
  const TcpCamera camera(draw_workbench(straight({-0.4, -0.005}, {0.4, -0.005}), kStyle), kConfig);
  const Blob seen_north = blob(render(camera, 0.0, 0.0, kPi / 2));
  EXPECT_NEAR(seen_north.row_edge, 32 + 0.005 * kPxPerM, 0.05);  // y < 0 is below centre
  EXPECT_NEAR(seen_north.col_edge, 32, 0.05);
  const Blob seen_east = blob(render(camera, 0.0, 0.0, 0.0));
  EXPECT_NEAR(seen_east.col_edge, 32 + 0.005 * kPxPerM, 0.05);  // image right = −y
  EXPECT_NEAR(seen_east.row_edge, 32, 0.05);
}

TEST(CameraRender, DotAppearsAtProjectedPositionForAnyPose) {
  const Eigen::Vector2d dot_m{0.02, 0.01};
  const TcpCamera camera(draw_workbench(task::Path{"dot", {dot_m}}, kStyle), kConfig);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> offset(-0.025, 0.025), yaw(-kPi, kPi);
  for (int i = 0; i < 20; ++i) {
    const double x = dot_m.x() + offset(rng), y = dot_m.y() + offset(rng), a = yaw(rng);
    const Blob b = blob(render(camera, x, y, a));
    const Eigen::Vector2d expected = workbench_to_image_px(dot_m, x, y, a, kConfig);  // centres
    EXPECT_NEAR(b.col_edge - 0.5, expected.x(), 0.05) << "pose " << x << " " << y << " " << a;
    EXPECT_NEAR(b.row_edge - 0.5, expected.y(), 0.05) << "pose " << x << " " << y << " " << a;
    const double area_px = kPi * std::pow(0.5 * kStyle.line_width_m * kPxPerM, 2);
    EXPECT_NEAR(b.weight, area_px, 0.05 * area_px);
  }
}

TEST(CameraRender, SubPixelMotionMovesTheLineSmoothly) {
  const TcpCamera camera(draw_workbench(vertical_line(0.0), kStyle), kConfig);
  for (double shift_px = 0.0; shift_px <= 1.0; shift_px += 0.125) {
    const Blob b = blob(render(camera, -shift_px / kPxPerM, 0.0, kPi / 2));  // camera moves left
    EXPECT_NEAR(b.col_edge, 32 + shift_px, 0.05) << shift_px;
  }
}

TEST(CameraRender, CentrePixelHasLineColourAndFarPixelsBackground) {
  const TcpCamera camera(draw_workbench(vertical_line(0.0), kStyle), kConfig);
  const Frame f = render(camera, 0.0, 0.0, kPi / 2);
  for (int ch = 0; ch < 3; ++ch) {
    EXPECT_NEAR(f[(32 * kN + 32) * 3 + ch], kStyle.line_rgb[ch], 1) << ch;
    EXPECT_NEAR(f[(32 * kN + 31) * 3 + ch], kStyle.line_rgb[ch], 1) << ch;
    for (int r : {0, 20, 63}) {
      for (int c : {0, 10, 53, 63}) EXPECT_NEAR(f[(r * kN + c) * 3 + ch], kStyle.background_rgb[ch], 1);
    }
  }
}

TEST(CameraRender, BeyondTheTextureIsBackground) {
  const TcpCamera camera(draw_workbench(vertical_line(0.0), kStyle), kConfig);
  const Frame f = render(camera, 5.0, 5.0, 0.3);  // far off the 1.2 × 1.04 m texture
  for (std::size_t i = 0; i < f.size(); ++i) EXPECT_EQ(f[i], kStyle.background_rgb[i % 3]) << i;
}

TEST(CameraRender, WithoutSupersamplingTheGeometryIsTheSame) {
  CameraConfig config = kConfig;
  config.supersample = 1;
  const TcpCamera camera(draw_workbench(vertical_line(0.01), kStyle), config);
  const Blob b = blob(render(camera, 0.0, 0.0, kPi / 2));
  EXPECT_NEAR(b.col_edge, 32 + 0.01 * kPxPerM, 0.05);
  EXPECT_NEAR(b.weight / kN, kStyle.line_width_m * kPxPerM, 0.05);
}

TEST(CameraRender, FineTextureIsPreShrunkWithoutMovingTheLine) {
  WorkbenchStyle fine = kStyle;
  fine.pixels_per_m = 4000;  // 4 px/mm, more than the camera's 2 × 64 / 0.096 = 1333 px/m
  fine.width_m = 0.31;
  fine.height_m = 0.29;  // odd sizes so the shrink factor rounds differently in x and y
  const TcpCamera camera(draw_workbench(straight({0.01, -0.2}, {0.013, 0.2}), fine), kConfig);
  EXPECT_LT(camera.sampled_pixels_per_m().x(), 1400);
  const TcpCamera coarse(draw_workbench(straight({0.01, -0.2}, {0.013, 0.2}), kStyle), kConfig);
  for (double yaw : {kPi / 2, 0.4}) {
    const Blob a = blob(render(camera, 0.0, 0.01, yaw)), b = blob(render(coarse, 0.0, 0.01, yaw));
    EXPECT_NEAR(a.col_edge, b.col_edge, 0.05);
    EXPECT_NEAR(a.row_edge, b.row_edge, 0.05);
    EXPECT_NEAR(a.weight, b.weight, 0.01 * b.weight);
  }
}

TEST(CameraRender, RendersAreDeterministicWithoutNoise) {
  const TcpCamera camera(draw_workbench(vertical_line(0.01), kStyle), kConfig);
  const Frame first = render(camera, 0.003, -0.02, 1.1);
  render(camera, 0.2, 0.1, -2.0);  // scratch buffers reused in between
  EXPECT_EQ(first, render(camera, 0.003, -0.02, 1.1));
}

TEST(CameraRender, BrightnessGainScalesTheMean) {
  const WorkbenchTexture texture = draw_workbench(vertical_line(0.0), kStyle);
  CameraConfig bright = kConfig;
  bright.brightness_gain = 1.2;
  const Frame plain = render(TcpCamera(texture, kConfig), 0.0, 0.0, kPi / 2);
  const Frame lit = render(TcpCamera(texture, bright), 0.0, 0.0, kPi / 2);
  double sum_plain = 0, sum_lit = 0;
  for (std::size_t i = 0; i < plain.size(); ++i) {
    sum_plain += plain[i];
    sum_lit += lit[i];
  }
  EXPECT_NEAR(sum_lit / sum_plain, 1.2, 0.005);

  bright.brightness_gain = 3.0;  // saturates instead of wrapping around
  const Frame burnt = render(TcpCamera(texture, bright), 0.0, 0.0, kPi / 2);
  EXPECT_EQ(burnt[2], 255);  // background blue 170 × 3
}

TEST(CameraRender, NoiseHasTheConfiguredSdAndFollowsTheRng) {
  const WorkbenchTexture texture = draw_workbench(vertical_line(0.3), kStyle);  // out of view
  CameraConfig noisy = kConfig;
  noisy.noise_sd = 8.0;
  const TcpCamera clean_camera(texture, kConfig), noisy_camera(texture, noisy);
  const Frame clean = render(clean_camera, 0.0, 0.0, 0.0);
  std::mt19937 rng(42);
  const Frame a = render(noisy_camera, 0.0, 0.0, 0.0, &rng);
  double sum = 0, sum_sq = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = double(a[i]) - clean[i];
    sum += d;
    sum_sq += d * d;
  }
  const double mean = sum / a.size();
  EXPECT_NEAR(mean, 0.0, 0.3);
  EXPECT_NEAR(std::sqrt(sum_sq / a.size() - mean * mean), 8.0, 0.3);  // + rounding's 1/12

  std::mt19937 same(42), other(43);
  EXPECT_EQ(a, render(noisy_camera, 0.0, 0.0, 0.0, &same));
  EXPECT_NE(a, render(noisy_camera, 0.0, 0.0, 0.0, &other));
  EXPECT_NE(a, render(noisy_camera, 0.0, 0.0, 0.0, &rng));  // the generator advanced
  Frame frame(noisy_camera.frame_bytes());
  EXPECT_THROW(noisy_camera.render(0, 0, 0, frame.data()), std::invalid_argument);
}

TEST(CameraRender, OtherResolutionsScaleTheSameGeometry) {
  CameraConfig config = kConfig;
  config.resolution_px = 32;
  const TcpCamera camera(draw_workbench(vertical_line(0.01), kStyle), config);
  EXPECT_EQ(camera.frame_bytes(), 32u * 32u * 3u);
  Frame f(camera.frame_bytes());
  camera.render(0.0, 0.0, kPi / 2, f.data());
  double sum = 0, wsum = 0;
  for (int r = 0; r < 32; ++r) {
    for (int c = 0; c < 32; ++c) {
      const double w = std::clamp((0x99 - f[(r * 32 + c) * 3 + 1]) / double(0x99 - 0x28), 0.0, 1.0);
      sum += w * (c + 0.5);
      wsum += w;
    }
  }
  EXPECT_NEAR(sum / wsum, 16 + 0.01 * 32 / config.footprint_m, 0.05);
}

}  // namespace
}  // namespace vpf::sim
