#include "sim_publisher/camera/tcp_camera.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace vpf::sim {
namespace {

void check(const WorkbenchTexture& texture, const CameraConfig& config) {
  if (texture.rgb.empty() || texture.rgb.type() != CV_8UC3) {
    throw std::invalid_argument("TcpCamera: the workbench texture must be a non-empty CV_8UC3 image");
  }
  if (!(texture.pixels_per_m > 0.0) || !texture.origin_px.allFinite()) {
    throw std::invalid_argument("TcpCamera: texture pixels_per_m must be > 0 and origin_px finite");
  }
  if (!(config.footprint_m > 0.0)) throw std::invalid_argument("TcpCamera: footprint_m must be > 0");
  if (config.resolution_px < 1 || config.resolution_px > 4096) {
    throw std::invalid_argument("TcpCamera: resolution_px must be in 1..4096");
  }
  if (config.supersample < 1 || config.supersample > 8) {
    throw std::invalid_argument("TcpCamera: supersample must be in 1..8");
  }
  if (!(config.brightness_gain >= 0.0) || !(config.noise_sd >= 0.0)) {
    throw std::invalid_argument("TcpCamera: brightness_gain and noise_sd must be >= 0");
  }
}

}  // namespace

TcpCamera::TcpCamera(const WorkbenchTexture& texture, const CameraConfig& config) : config_(config) {
  check(texture, config);
  const double wanted_pixels_per_m = config.supersample * config.resolution_px / config.footprint_m;
  if (texture.pixels_per_m > wanted_pixels_per_m) {
    // Shrink once with INTER_AREA (a true box filter) so the per-frame bilinear warp never
    // skips texels. Sizes round to whole pixels, so recompute the exact scale per axis.
    const double factor = wanted_pixels_per_m / texture.pixels_per_m;
    const cv::Size size(std::max(1, static_cast<int>(std::lround(texture.rgb.cols * factor))),
                        std::max(1, static_cast<int>(std::lround(texture.rgb.rows * factor))));
    cv::resize(texture.rgb, texture_rgb_, size, 0, 0, cv::INTER_AREA);
    const Eigen::Vector2d scale(static_cast<double>(size.width) / texture.rgb.cols,
                                static_cast<double>(size.height) / texture.rgb.rows);
    sampled_pixels_per_m_ = texture.pixels_per_m * scale;
    // Pixel centres map as (p + 0.5)·scale − 0.5 under a resize.
    origin_px_ = (texture.origin_px.array() + 0.5) * scale.array() - 0.5;
  } else {
    texture_rgb_ = texture.rgb.clone();  // the camera must not change if the caller's texture does
    sampled_pixels_per_m_ = {texture.pixels_per_m, texture.pixels_per_m};
    origin_px_ = texture.origin_px;
  }
  border_mode_ = texture.outside_rgb ? cv::BORDER_CONSTANT : cv::BORDER_REPLICATE;
  if (texture.outside_rgb) border_rgb_ = cv::Scalar(*texture.outside_rgb);

  const int n = config.resolution_px;
  const int m = config.supersample * n;
  if (config.supersample > 1) supersampled_.create(m, m, CV_8UC3);
  frame_.create(n, n, CV_8UC3);
  frame_f32_.create(n, n, CV_32FC3);
  noise_f32_.create(n, n, CV_32FC3);
}

cv::Matx33d TcpCamera::homography(double x_m, double y_m, double yaw_rad) const {
  const int m = config_.supersample * config_.resolution_px;
  const double metres_per_px = config_.footprint_m / m;
  const double centre_px = 0.5 * (m - 1);
  // Buffer pixel (col, row) → camera-plane metres (right, up); row grows downwards.
  const cv::Matx33d camera_from_buffer(metres_per_px, 0.0, -metres_per_px * centre_px, 0.0, -metres_per_px,
                                       metres_per_px * centre_px, 0.0, 0.0, 1.0);
  // (right, up) → workbench metres: columns are the image-right and image-up directions.
  const Eigen::Vector2d right = task::image_right(yaw_rad), up = task::image_up(yaw_rad);
  const cv::Matx33d workbench_from_camera(right.x(), up.x(), x_m, right.y(), up.y(), y_m, 0.0, 0.0, 1.0);
  // Workbench metres → texture pixels; rows grow as y falls.
  const cv::Matx33d texture_from_workbench(sampled_pixels_per_m_.x(), 0.0, origin_px_.x(), 0.0,
                                           -sampled_pixels_per_m_.y(), origin_px_.y(), 0.0, 0.0, 1.0);
  return texture_from_workbench * workbench_from_camera * camera_from_buffer;
}

void TcpCamera::render(double x_m, double y_m, double yaw_rad, uint8_t* rgb_out, std::mt19937* rng) const {
  if (rgb_out == nullptr) throw std::invalid_argument("TcpCamera::render: rgb_out is null");
  if (!std::isfinite(x_m) || !std::isfinite(y_m) || !std::isfinite(yaw_rad)) {
    throw std::invalid_argument("TcpCamera::render: the pose must be finite");
  }
  const bool noisy = config_.noise_sd > 0.0;
  if (noisy && rng == nullptr) {
    throw std::invalid_argument("TcpCamera::render: noise_sd > 0 needs an rng");
  }
  const int n = config_.resolution_px;
  cv::Mat out(n, n, CV_8UC3, rgb_out);  // a header over the caller's bytes: no copy, no allocation
  const bool adjust = noisy || config_.brightness_gain != 1.0;
  cv::Mat& sampled = config_.supersample > 1 ? supersampled_ : (adjust ? frame_ : out);

  const cv::Matx33d h = homography(x_m, y_m, yaw_rad);
  const int flags = cv::INTER_LINEAR | cv::WARP_INVERSE_MAP;  // h maps output → texture
  if (h(2, 0) == 0.0 && h(2, 1) == 0.0 && h(2, 2) == 1.0) {
    const cv::Matx23d affine(h(0, 0), h(0, 1), h(0, 2), h(1, 0), h(1, 1), h(1, 2));
    cv::warpAffine(texture_rgb_, sampled, affine, sampled.size(), flags, border_mode_, border_rgb_);
  } else {
    cv::warpPerspective(texture_rgb_, sampled, h, sampled.size(), flags, border_mode_, border_rgb_);
  }
  if (config_.supersample > 1) {
    // An integer factor: INTER_AREA is an exact supersample × supersample box average.
    cv::resize(supersampled_, adjust ? frame_ : out, cv::Size(n, n), 0, 0, cv::INTER_AREA);
  }
  if (!adjust) return;

  if (!noisy) {
    frame_.convertTo(out, CV_8U, config_.brightness_gain);  // saturates at 0 and 255
    return;
  }
  frame_.convertTo(frame_f32_, CV_32F, config_.brightness_gain);
  // cv::RNG's Ziggurat is ≈ 10× faster than std::normal_distribution for 12288 values;
  // seeding it from *rng keeps the noise a function of the caller's generator only.
  const uint64_t seed = (static_cast<uint64_t>((*rng)()) << 32) | (*rng)();
  cv::RNG(seed).fill(noise_f32_, cv::RNG::NORMAL, 0.0, config_.noise_sd);
  frame_f32_ += noise_f32_;
  frame_f32_.convertTo(out, CV_8U);  // rounds and saturates
}

}  // namespace vpf::sim
