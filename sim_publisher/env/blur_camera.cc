#include "sim_publisher/env/blur_camera.h"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace vpf::sim {
namespace {

CameraConfig clean(CameraConfig config) {
  config.brightness_gain = 1.0;
  config.noise_sd = 0.0;
  return config;
}

}  // namespace

BlurCamera::BlurCamera(const WorkbenchTexture& texture, const CameraConfig& config)
    : config_(config), clean_(texture, clean(config)) {
  const int n = config.resolution_px;
  frame_.create(n, n, CV_8UC3);
  sum_f32_.create(n, n, CV_32FC3);
  noise_f32_.create(n, n, CV_32FC3);
}

void BlurCamera::render(const std::vector<PlanarPose>& poses, double gain, uint8_t* rgb_out, std::mt19937* rng) const {
  if (poses.empty()) throw std::invalid_argument("BlurCamera::render: no pose");
  if (config_.noise_sd > 0 && rng == nullptr) throw std::invalid_argument("BlurCamera::render: noise needs an rng");
  sum_f32_.setTo(cv::Scalar::all(0));
  for (const PlanarPose& pose : poses) {
    clean_.render(pose.x_m, pose.y_m, pose.yaw_rad, frame_.data);
    cv::accumulate(frame_, sum_f32_);
  }
  sum_f32_ *= gain / static_cast<double>(poses.size());
  if (config_.noise_sd > 0) {
    // As TcpCamera: cv::RNG's Gaussian fill, seeded from the caller's generator.
    const uint64_t seed = (static_cast<uint64_t>((*rng)()) << 32) | (*rng)();
    cv::RNG(seed).fill(noise_f32_, cv::RNG::NORMAL, 0.0, config_.noise_sd);
    sum_f32_ += noise_f32_;
  }
  const int n = config_.resolution_px;
  cv::Mat out(n, n, CV_8UC3, rgb_out);
  sum_f32_.convertTo(out, CV_8U);  // rounds and saturates
}

}  // namespace vpf::sim
