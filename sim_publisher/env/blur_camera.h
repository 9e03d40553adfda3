#pragma once
// The tool camera of a realism profile (realism.h): the average of several clean renders
// along the poses an exposure spans (motion blur), then a brightness gain for this instant
// (lighting drift) and sensor noise. The plain TcpCamera stays the `ideal` camera.
//
// Contract: render() takes >= 1 camera poses (already mount-corrected), the gain for this
// image and, when the config's noise_sd > 0, the rng to draw noise from (as TcpCamera).
// Buffers are allocated in the constructor; not thread-safe (one per SimWorld).

#include <cstdint>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "sim_publisher/camera/tcp_camera.h"
#include "sim_publisher/env/tcp_motion.h"

namespace vpf::sim {

class BlurCamera {
 public:
  BlurCamera(const WorkbenchTexture& texture, const CameraConfig& config);
  void render(const std::vector<PlanarPose>& poses, double gain, uint8_t* rgb_out, std::mt19937* rng) const;
  const CameraConfig& config() const { return config_; }

 private:
  CameraConfig config_;
  TcpCamera clean_;        // gain 1, no noise
  mutable cv::Mat frame_;  // one render, CV_8UC3
  mutable cv::Mat sum_f32_, noise_f32_;
};

}  // namespace vpf::sim
