// TcpCamera::render must not allocate image buffers once warmed up (it runs thousands of
// times a second). Its speed is measured by bench/sim_steps, not asserted here.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "sim_publisher/camera/tcp_camera.h"
#include "sim_publisher/camera/workbench_randomisation.h"

namespace vpf::sim {
namespace {

// Counts cv::Mat allocations of image buffers (8-bit or float RGB), the kind render() keeps
// as scratch. cv::warpAffine itself allocates small coordinate maps (CV_16SC2 and CV_16UC1,
// one pair per 32-row stripe) on every call; that is inside OpenCV and not counted.
class CountingMatAllocator : public cv::MatAllocator {
 public:
  explicit CountingMatAllocator(cv::MatAllocator* inner) : inner_(inner) {}
  cv::UMatData* allocate(int dims, const int* sizes, int type, void* data, size_t* step, cv::AccessFlag flags,
                         cv::UMatUsageFlags usage) const override {
    if (type == CV_8UC3 || type == CV_32FC3) ++count;
    return inner_->allocate(dims, sizes, type, data, step, flags, usage);
  }
  bool allocate(cv::UMatData* data, cv::AccessFlag flags, cv::UMatUsageFlags usage) const override {
    return inner_->allocate(data, flags, usage);
  }
  void deallocate(cv::UMatData* data) const override { inner_->deallocate(data); }
  mutable long count = 0;

 private:
  cv::MatAllocator* inner_;
};

// A pose sequence like closed-loop following: small steps along a wavy line, turning.
struct Pose {
  double x, y, yaw;
};
std::vector<Pose> trajectory(int n) {
  std::vector<Pose> poses;
  for (int i = 0; i < n; ++i) {
    const double x = -0.45 + 0.9 * i / n;
    poses.push_back({x, 0.2 * std::sin(6 * x), std::atan2(1.2 * std::cos(6 * x), 1.0)});
  }
  return poses;
}

void warm_up(const TcpCamera& camera, const std::vector<Pose>& poses, std::mt19937* rng) {
  std::vector<uint8_t> frame(camera.frame_bytes());
  for (const Pose& p : poses) camera.render(p.x, p.y, p.yaw, frame.data(), rng);
}

TEST(CameraBuffers, RenderReusesItsBuffersAfterWarmUp) {
  cv::setNumThreads(1);
  std::mt19937 rng(1);
  WorkbenchRandomisation random;
  random.enabled = true;
  const WorkbenchTexture texture =
      randomised_workbench(task::Path{"wave", {{-0.5, 0.0}, {0.0, 0.2}, {0.5, -0.2}}}, WorkbenchStyle{}, random, rng);
  const std::vector<Pose> poses = trajectory(200);

  struct Case {
    const char* name;
    int supersample;
    double gain, noise;
  };
  for (const Case& c : {Case{"supersample 2", 2, 1.0, 0.0}, Case{"supersample 1", 1, 1.0, 0.0},
                        Case{"supersample 2 + gain + noise", 2, 1.1, 3.0}}) {
    CameraConfig config;
    config.supersample = c.supersample;
    config.brightness_gain = c.gain;
    config.noise_sd = c.noise;
    const TcpCamera camera(texture, config);
    warm_up(camera, poses, &rng);

    // Warmed up (above): further renders allocate no image buffers.
    cv::MatAllocator* const previous = cv::Mat::getDefaultAllocator();
    CountingMatAllocator counting(previous);
    cv::Mat::setDefaultAllocator(&counting);
    std::vector<uint8_t> frame(camera.frame_bytes());
    for (int i = 0; i < 100; ++i) camera.render(poses[i].x, poses[i].y, poses[i].yaw, frame.data(), &rng);
    EXPECT_EQ(counting.count, 0) << c.name;
    const cv::Mat probe(4, 4, CV_8UC3);  // the counter does see image allocations
    EXPECT_EQ(counting.count, 1);
    cv::Mat::setDefaultAllocator(previous);
  }
}

}  // namespace
}  // namespace vpf::sim
