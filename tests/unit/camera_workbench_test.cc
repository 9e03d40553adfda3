// Workbench textures: drawn paths, photographs loaded from files, PNG output.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "sim_publisher/camera/png_writer.h"
#include "sim_publisher/camera/tcp_camera.h"
#include "sim_publisher/camera/workbench.h"

namespace vpf::sim {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

// A fresh folder per test, removed afterwards.
class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("vpf_camera_test_" + std::to_string(std::random_device{}()))) {
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

TEST(CameraWorkbench, DrawnTextureIsCentredAndScaled) {
  const WorkbenchTexture t = draw_workbench(task::Path{"empty", {}}, WorkbenchStyle{});
  EXPECT_EQ(t.rgb.cols, 1200);
  EXPECT_EQ(t.rgb.rows, 1040);
  EXPECT_EQ(t.rgb.type(), CV_8UC3);
  EXPECT_TRUE(t.to_pixel({0, 0}).isApprox(Eigen::Vector2d{599.5, 519.5}));
  EXPECT_TRUE(t.to_pixel({0.1, 0.2}).isApprox(Eigen::Vector2d{699.5, 319.5}));  // y up = row down
  ASSERT_TRUE(t.outside_rgb.has_value());
  EXPECT_EQ(*t.outside_rgb, (cv::Vec3b{0x8C, 0x99, 0xAA}));
  EXPECT_EQ(
      cv::countNonZero(t.rgb.reshape(1) != cv::Mat(t.rgb.size(), CV_8UC3, cv::Scalar(0x8C, 0x99, 0xAA)).reshape(1)), 0);
}

TEST(CameraWorkbench, LineHasExactWidthColourAndRoundCaps) {
  WorkbenchStyle style;
  style.line_width_m = 0.0045;  // 4.5 px: not a whole number of pixels
  const WorkbenchTexture t = draw_workbench(task::Path{"l", {{-0.1, 0.0}, {0.1, 0.0}, {0.1, 0.1}}}, style);
  const cv::Vec3b line = style.line_rgb, bg = style.background_rgb;
  auto weight = [&](int col, int row) { return (bg[1] - t.rgb.at<cv::Vec3b>(row, col)[1]) / double(bg[1] - line[1]); };
  // Across the horizontal leg: total coverage = width; centre texel = line colour.
  const int col = static_cast<int>(t.to_pixel({0.0, 0.0}).x());
  double sum = 0;
  for (int row = 500; row < 540; ++row) sum += weight(col, row);
  EXPECT_NEAR(sum, 4.5, 0.02);
  EXPECT_EQ(t.rgb.at<cv::Vec3b>(static_cast<int>(t.to_pixel({0, 0}).y()), col), line);
  // Round cap at the start: 2 px before the end is still inked, 3 px before is not.
  const Eigen::Vector2d start = t.to_pixel({-0.1, 0.0});
  EXPECT_GT(weight(static_cast<int>(start.x()) - 1, static_cast<int>(start.y())), 0.9);
  EXPECT_EQ(weight(static_cast<int>(start.x()) - 4, static_cast<int>(start.y())), 0.0);
  // The corner is filled (round join), far texels untouched.
  const Eigen::Vector2d corner = t.to_pixel({0.1, 0.0});
  EXPECT_EQ(t.rgb.at<cv::Vec3b>(static_cast<int>(corner.y()), static_cast<int>(corner.x())), line);
  EXPECT_EQ(t.rgb.at<cv::Vec3b>(100, 100), bg);
}

TEST(CameraWorkbench, BadStylesAndPathsAreRejected) {
  WorkbenchStyle style;
  style.line_width_m = 0;
  EXPECT_THROW(draw_workbench(task::Path{}, style), std::invalid_argument);
  EXPECT_THROW(draw_workbench(task::Path{"nan", {{std::nan(""), 0.0}}}, WorkbenchStyle{}), std::invalid_argument);
}

TEST(CameraWorkbench, LoadErrorsNameTheFile) {
  TempDir dir;
  const std::string missing = dir.file("no_such_bench.png");
  const std::string empty = dir.file("empty_bench.png");
  const std::string garbage = dir.file("garbage_bench.png");
  std::ofstream(empty).close();
  std::ofstream(garbage) << "this is not a PNG";
  for (const std::string& file : {missing, empty, garbage, dir.file("")}) {
    try {
      load_workbench_image(file, 1000, {0, 0});
      ADD_FAILURE() << "no error for " << file;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(load_workbench_image(garbage, 0.0, {0, 0}), std::invalid_argument);
}

TEST(CameraWorkbench, PhotoWrittenAndLoadedRendersTheExpectedPatch) {
  TempDir dir;
  // A 0.2 m × 0.15 m "photo" at 2000 px/m, gray with a blue square covering
  // x ∈ [0.01, 0.03], y ∈ [0.005, 0.025]. Workbench (0, 0) is off centre, on a pixel corner
  // (150.5, 100.5), so that the square's edges fall on pixel edges: exactly 40 × 40 px.
  const double ppm = 2000;
  const Eigen::Vector2d origin{150.5, 100.5};
  std::vector<uint8_t> photo(400 * 300 * 3);
  for (int row = 0; row < 300; ++row) {
    for (int col = 0; col < 400; ++col) {
      const double x = (col - origin.x()) / ppm, y = (origin.y() - row) / ppm;
      const bool blue = x >= 0.01 && x <= 0.03 && y >= 0.005 && y <= 0.025;
      uint8_t* p = &photo[(row * 400 + col) * 3];
      p[0] = blue ? 20 : 130;
      p[1] = blue ? 30 : 130;
      p[2] = blue ? 220 : 130;
    }
  }
  const std::string file = dir.file("bench.png");
  write_png(file, photo.data(), 400, 300);
  const WorkbenchTexture t = load_workbench_image(file, ppm, origin);
  EXPECT_EQ(t.rgb.at<cv::Vec3b>(0, 0), (cv::Vec3b{130, 130, 130}));
  EXPECT_FALSE(t.outside_rgb.has_value());

  const CameraConfig config;
  const TcpCamera camera(t, config);
  std::vector<uint8_t> f(camera.frame_bytes());
  for (double yaw : {kPi / 2, 0.0, 1.0}) {
    camera.render(0.02, 0.015, yaw, f.data());  // centred on the square
    double col_sum = 0, row_sum = 0, count = 0;
    for (int i = 0; i < 64 * 64; ++i) {
      const double w = std::clamp((f[i * 3 + 2] - 130) / 90.0, 0.0, 1.0);
      col_sum += w * (i % 64);
      row_sum += w * (i / 64);
      count += w;
    }
    EXPECT_NEAR(col_sum / count, 31.5, 0.05) << yaw;
    EXPECT_NEAR(row_sum / count, 31.5, 0.05) << yaw;
    EXPECT_NEAR(count, std::pow(0.02 * 64 / config.footprint_m, 2), 0.5) << yaw;  // 13.3² px
    EXPECT_NEAR(f[(32 * 64 + 32) * 3 + 2], 220, 1);
  }
  // Square's corner (0.03, 0.025) seen with yaw π/2 lies up-right of centre.
  camera.render(0.03, 0.025, kPi / 2, f.data());
  EXPECT_NEAR(f[(34 * 64 + 29) * 3 + 2], 220, 1);  // down-left of the corner: inside
  EXPECT_NEAR(f[(29 * 64 + 34) * 3 + 2], 130, 1);  // up-right: outside
  // Beyond the photo's edge the edge pixels repeat.
  camera.render(0.5, 0.5, 0.0, f.data());
  EXPECT_EQ(f[0], 130);
}

TEST(CameraWorkbench, CommittedFixtureLoadsUnmirrored) {
  // tests/data/workbench/l_shape.png, described in tests/data/workbench/README.md.
  const WorkbenchTexture t =
      load_workbench_image(std::string(VPF_SOURCE_DIR) + "/tests/data/workbench/l_shape.png", 2000, {119.5, 99.5});
  const TcpCamera camera(t, CameraConfig{});
  std::vector<uint8_t> f(camera.frame_bytes());
  camera.render(0.0, 0.0, kPi / 2, f.data());
  auto red = [&](Eigen::Vector2d point_m) {
    const Eigen::Vector2d px = workbench_to_image_px(point_m, 0, 0, kPi / 2, CameraConfig{});
    const uint8_t* p = &f[(std::lround(px.y()) * 64 + std::lround(px.x())) * 3];
    return p[0] < 140 && p[1] < 80;  // dark red line, not gray background
  };
  EXPECT_TRUE(red({-0.02, 0.0}));    // vertical leg at x = −0.02
  EXPECT_TRUE(red({0.01, 0.03}));    // horizontal leg at y = +0.03, to the right
  EXPECT_FALSE(red({0.02, 0.0}));    // the mirror image of the vertical leg
  EXPECT_FALSE(red({0.01, -0.03}));  // the mirror image of the horizontal leg
}

TEST(CameraPngWriter, WritesRgbInTheRightOrderAndNamesFailingFiles) {
  TempDir dir;
  const std::vector<uint8_t> rgb{255, 0, 0, 0, 0, 255};  // red, blue
  write_png(dir.file("two.png"), rgb.data(), 2, 1);
  const cv::Mat bgr = cv::imread(dir.file("two.png"));
  ASSERT_EQ(bgr.cols, 2);
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), (cv::Vec3b{0, 0, 255}));  // OpenCV stores BGR
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 1), (cv::Vec3b{255, 0, 0}));
  const std::string bad = dir.file("no_such_folder/frame.png");
  try {
    write_png(bad, rgb.data(), 2, 1);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_png(dir.file("x.png"), nullptr, 2, 1), std::invalid_argument);
}

}  // namespace
}  // namespace vpf::sim
