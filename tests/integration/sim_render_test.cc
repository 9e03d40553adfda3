// `vpf sim --render-to DIR` writes every camera frame as a PNG a person can open: one
// per observation, 64x64, showing the line (the path colour) at the image centre.
// DDS domains: 119.
#include <gtest/gtest.h>

#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "tests/integration/child_process.h"

namespace vpf::testing {
namespace {

TEST(SimRender, OnePngPerObservationWithTheLineInTheMiddle) {
  const auto dir = std::filesystem::temp_directory_path() / ("vpf_render_" + std::to_string(getpid()));
  std::string err;
  ASSERT_EQ(run_to_end("vpf-sim",
                       {"--path", "test", "--render-to", dir.string(), "--wait-subscribers", "0", "--domain", "119",
                        "--quiet"},
                       &err),
            0)
      << err;
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const cv::Mat bgr = cv::imread(entry.path().string());
    ASSERT_EQ(bgr.rows, 64);
    ASSERT_EQ(bgr.cols, 64);
    const cv::Vec3b centre = bgr.at<cv::Vec3b>(32, 32);  // BGR of #782829 is (0x29, 0x28, 0x78)
    EXPECT_NEAR(centre[2], 0x78, 25) << entry.path();
    EXPECT_NEAR(centre[1], 0x28, 25) << entry.path();
    ++files;
  }
  EXPECT_EQ(files, 145u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vpf::testing
