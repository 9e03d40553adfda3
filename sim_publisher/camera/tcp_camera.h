#pragma once
// The simulated 64×64 RGB camera at the TCP, looking straight down at the workbench.
// Pose and pixel conventions: see camera_config.h.
//
// How an image is made: the image of a plane seen by a pinhole camera is a homography of
// it. For this camera (optical axis perpendicular to the bench) the homography is affine —
// a rotation, a scale and a shift — but it is kept as a full 3×3 matrix so that a tilted
// camera only has to supply another matrix (K·[r1 r2 t] of the plane z = 0). Affine
// matrices are warped with cv::warpAffine, which gives the same result ≈ 40 % faster than
// cv::warpPerspective.
//
// Anti-aliasing (cv::warpPerspective's INTER_AREA silently acts as bilinear, which aliases
// a 1 px/mm texture seen at 1.5 mm/px): the constructor shrinks the texture once, with
// INTER_AREA, to at most supersample·N / footprint px per metre; render() samples it
// bilinearly into a supersample·N square buffer and box-averages that down to N × N.
//
// Cost per 64 × 64 frame, one core (cv::setNumThreads(1)), Zen 5, measured by
// tests/unit/camera_timing_test.cc: supersample 2 ≈ 52–55 µs idle (65–85 µs while other
// jobs share the core), supersample 1 ≈ 17–22 µs; sensor noise adds ≈ 30 µs (cv::RNG's
// Gaussian fill of 12288 values). Almost all of it is cv::warpAffine's bilinear sampling.

#include <cstddef>
#include <cstdint>
#include <random>

#include <opencv2/core.hpp>

#include "sim_publisher/camera/camera_config.h"
#include "sim_publisher/camera/workbench.h"

namespace vpf::sim {

class TcpCamera {
 public:
  // Copies what it needs of `texture` (it may be destroyed afterwards). Throws
  // std::invalid_argument for an empty or non-CV_8UC3 texture or a bad config
  // (footprint ≤ 0, resolution outside 1–4096, supersample outside 1–8, gain or noise < 0).
  TcpCamera(const WorkbenchTexture& texture, const CameraConfig& config);

  // Renders the view from pose (x_m, y_m, yaw_rad) into rgb_out (frame_bytes() bytes,
  // 12288 for 64 × 64). Without noise the result depends on the pose only. With
  // config.noise_sd > 0 the noise is drawn from *rng, which must then be given
  // (std::invalid_argument otherwise, and for a non-finite pose). Not thread-safe: render() reuses scratch buffers,
  // so use one TcpCamera per thread. Its own image buffers are allocated once, in the
  // constructor (cv::warpAffine still allocates small coordinate maps inside OpenCV).
  void render(double x_m, double y_m, double yaw_rad, uint8_t* rgb_out, std::mt19937* rng = nullptr) const;

  // Maps supersampled-buffer pixel (col, row, 1) to homogeneous coordinates in the
  // (pre-shrunk) texture; exposed for tests and for a future tilted camera.
  cv::Matx33d homography(double x_m, double y_m, double yaw_rad) const;

  std::size_t frame_bytes() const {
    return static_cast<std::size_t>(config_.resolution_px) * config_.resolution_px * 3;
  }
  const CameraConfig& config() const { return config_; }
  // Scale of the texture actually sampled, after pre-shrinking (px per metre along x, y).
  Eigen::Vector2d sampled_pixels_per_m() const { return sampled_pixels_per_m_; }

 private:
  CameraConfig config_;
  cv::Mat texture_rgb_;                   // pre-shrunk copy, CV_8UC3 RGB
  Eigen::Vector2d sampled_pixels_per_m_;  // may differ slightly in x and y after rounding
  Eigen::Vector2d origin_px_;             // workbench (0, 0) in texture_rgb_
  int border_mode_;                       // BORDER_CONSTANT or BORDER_REPLICATE
  cv::Scalar border_rgb_;

  // Scratch, reused across render() calls.
  mutable cv::Mat supersampled_;  // (supersample·N)², CV_8UC3
  mutable cv::Mat frame_;         // N², CV_8UC3, before gain and noise
  mutable cv::Mat frame_f32_;     // N², CV_32FC3
  mutable cv::Mat noise_f32_;     // N², CV_32FC3
};

}  // namespace vpf::sim
