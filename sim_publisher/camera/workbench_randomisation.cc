#include "sim_publisher/camera/workbench_randomisation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "sim_publisher/camera/line_raster.h"

namespace vpf::sim {
namespace {

void check(const WorkbenchRandomisation& random) {
  if (random.background_jitter < 0 || random.line_jitter < 0 || random.grain_sd < 0.0 ||
      random.gradient_amplitude < 0.0 || random.blotch_amplitude < 0.0 || random.distractor_count < 0) {
    throw std::invalid_argument("WorkbenchRandomisation: jitters, amplitudes, grain and counts must be >= 0");
  }
  if (!(random.line_width_min_m > 0.0) || random.line_width_min_m > random.line_width_max_m) {
    throw std::invalid_argument("WorkbenchRandomisation: need 0 < line_width_min_m <= line_width_max_m");
  }
  if (!(random.blotch_size_m > 0.0)) {
    throw std::invalid_argument("WorkbenchRandomisation: blotch_size_m must be > 0");
  }
}

cv::Vec3b jitter(const cv::Vec3b& colour, int range, std::mt19937& rng) {
  std::uniform_int_distribution<int> offset(-range, range);
  cv::Vec3b out;
  for (int ch = 0; ch < 3; ++ch) out[ch] = cv::saturate_cast<uchar>(colour[ch] + offset(rng));
  return out;
}

// Relative brightness change per texel: a linear ramp in a random direction plus smooth
// blotches (a coarse grid of random values, upsampled with bicubic interpolation).
cv::Mat lighting_gain(cv::Size size, double pixels_per_m, const WorkbenchRandomisation& random, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double angle = std::uniform_real_distribution<double>(0.0, 2.0 * std::numbers::pi)(rng);
  const double half_diagonal_px = 0.5 * std::hypot(size.width, size.height);
  const double gx = random.gradient_amplitude * std::cos(angle) / half_diagonal_px;
  const double gy = random.gradient_amplitude * std::sin(angle) / half_diagonal_px;

  const double cell_px = random.blotch_size_m * pixels_per_m;
  const int grid_cols = 2 + static_cast<int>(std::ceil(size.width / cell_px));
  const int grid_rows = 2 + static_cast<int>(std::ceil(size.height / cell_px));
  cv::Mat grid(grid_rows, grid_cols, CV_32F);
  for (int r = 0; r < grid_rows; ++r) {
    for (int c = 0; c < grid_cols; ++c) {
      grid.at<float>(r, c) = static_cast<float>(random.blotch_amplitude * unit(rng));
    }
  }
  cv::Mat gain;
  cv::resize(grid, gain, size, 0, 0, cv::INTER_CUBIC);

  for (int row = 0; row < size.height; ++row) {
    float* g = gain.ptr<float>(row);
    for (int col = 0; col < size.width; ++col) {
      g[col] += static_cast<float>(1.0 + gx * (col - 0.5 * size.width) + gy * (row - 0.5 * size.height));
    }
  }
  return gain;
}

// Faint neutral smudges: short round-capped strokes in a darker or lighter shade of the
// background, painted in a small region of interest around each.
void paint_distractors(cv::Mat& rgb, double pixels_per_m, const cv::Vec3b& background, int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> col_px(0.0, rgb.cols - 1.0), row_px(0.0, rgb.rows - 1.0);
  std::uniform_real_distribution<double> radius_m(0.002, 0.012), length_m(0.0, 0.02);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi), shade(0.05, 0.2);
  std::bernoulli_distribution darker(0.5);
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2d a{col_px(rng), row_px(rng)};
    const double theta = angle(rng);
    const Eigen::Vector2d b = a + length_m(rng) * pixels_per_m * Eigen::Vector2d{std::cos(theta), std::sin(theta)};
    const double radius_px = radius_m(rng) * pixels_per_m;
    const double factor = darker(rng) ? 1.0 - shade(rng) : 1.0 + shade(rng);
    const cv::Vec3b colour(cv::saturate_cast<uchar>(background[0] * factor),
                           cv::saturate_cast<uchar>(background[1] * factor),
                           cv::saturate_cast<uchar>(background[2] * factor));

    const cv::Rect box = cv::Rect(cv::Point(static_cast<int>(std::min(a.x(), b.x()) - radius_px - 2),
                                            static_cast<int>(std::min(a.y(), b.y()) - radius_px - 2)),
                                  cv::Point(static_cast<int>(std::max(a.x(), b.x()) + radius_px + 3),
                                            static_cast<int>(std::max(a.y(), b.y()) + radius_px + 3))) &
                         cv::Rect(0, 0, rgb.cols, rgb.rows);
    if (box.empty()) continue;
    cv::Mat roi = rgb(box);
    const Eigen::Vector2d shift(box.x, box.y);
    paint_polyline(roi, {a - shift, b - shift}, 2.0 * radius_px, colour);
  }
}

}  // namespace

WorkbenchStyle randomised_style(const WorkbenchStyle& style, const WorkbenchRandomisation& random, std::mt19937& rng) {
  check(random);
  if (!random.enabled) return style;
  WorkbenchStyle out = style;
  out.background_rgb = jitter(style.background_rgb, random.background_jitter, rng);
  out.line_rgb = jitter(style.line_rgb, random.line_jitter, rng);
  out.line_width_m = std::uniform_real_distribution<double>(random.line_width_min_m, random.line_width_max_m)(rng);
  return out;
}

WorkbenchTexture randomised_workbench(const task::Path& path, const WorkbenchStyle& style,
                                      const WorkbenchRandomisation& random, std::mt19937& rng) {
  const WorkbenchStyle drawn = randomised_style(style, random, rng);
  if (!random.enabled) return draw_workbench(path, style);

  // Smudges go under the line (ink over stains), so draw the bench without the line first.
  WorkbenchTexture texture = draw_workbench(task::Path{path.name, {}}, drawn);
  paint_distractors(texture.rgb, texture.pixels_per_m, drawn.background_rgb, random.distractor_count, rng);
  std::vector<Eigen::Vector2d> points_px;
  points_px.reserve(path.waypoints_m.size());
  for (const Eigen::Vector2d& waypoint : path.waypoints_m) {
    if (!waypoint.allFinite()) {
      throw std::invalid_argument("randomised_workbench: path '" + path.name + "' has a non-finite waypoint");
    }
    points_px.push_back(texture.to_pixel(waypoint));
  }
  paint_polyline(texture.rgb, points_px, drawn.line_width_m * drawn.pixels_per_m, drawn.line_rgb);

  const cv::Mat gain = lighting_gain(texture.rgb.size(), texture.pixels_per_m, random, rng);
  cv::Mat grain(texture.rgb.size(), CV_32FC3, cv::Scalar::all(0.0));
  if (random.grain_sd > 0.0) {
    // cv::RNG fills a whole image much faster than std::normal_distribution; seed it from
    // the caller's generator so the result still depends on that seed only.
    const uint64_t seed = (static_cast<uint64_t>(rng()) << 32) | rng();
    cv::RNG(seed).fill(grain, cv::RNG::NORMAL, 0.0, random.grain_sd);
  }
  for (int row = 0; row < texture.rgb.rows; ++row) {
    cv::Vec3b* px = texture.rgb.ptr<cv::Vec3b>(row);
    const float* g = gain.ptr<float>(row);
    const cv::Vec3f* n = grain.ptr<cv::Vec3f>(row);
    for (int col = 0; col < texture.rgb.cols; ++col) {
      for (int ch = 0; ch < 3; ++ch) px[col][ch] = cv::saturate_cast<uchar>(px[col][ch] * g[col] + n[col][ch]);
    }
  }
  return texture;
}

}  // namespace vpf::sim
