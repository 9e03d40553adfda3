#include "sim_publisher/camera/line_raster.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vpf::sim {
namespace {

// Distance from p to the segment [a, b] (a == b is a point).
double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length_sq = ab.squaredNorm();
  const double t = length_sq > 0.0 ? std::clamp((p - a).dot(ab) / length_sq, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Raises `coverage` (CV_32F, same size as the image) to this segment's coverage inside
// the segment's bounding box. Taking the maximum over segments makes joins seamless: a
// pixel near a join is covered as much as its nearest segment covers it.
void cover_segment(cv::Mat& coverage, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double half_width_px) {
  const double reach = half_width_px + 1.0;  // coverage is zero beyond half width + 0.5
  // Clamp in double before converting, so far-away points cannot overflow an int.
  auto first = [](double v, int size) {
    return static_cast<int>(std::clamp(std::floor(v), 0.0, static_cast<double>(size)));
  };
  auto last = [](double v, int size) {
    return static_cast<int>(std::clamp(std::ceil(v), -1.0, static_cast<double>(size - 1)));
  };
  const int col0 = first(std::min(a.x(), b.x()) - reach, coverage.cols);
  const int col1 = last(std::max(a.x(), b.x()) + reach, coverage.cols);
  const int row0 = first(std::min(a.y(), b.y()) - reach, coverage.rows);
  const int row1 = last(std::max(a.y(), b.y()) + reach, coverage.rows);
  for (int row = row0; row <= row1; ++row) {
    float* out = coverage.ptr<float>(row);
    for (int col = col0; col <= col1; ++col) {
      const double d = distance_to_segment({col, row}, a, b);
      const float c = static_cast<float>(std::clamp(half_width_px - d + 0.5, 0.0, 1.0));
      out[col] = std::max(out[col], c);
    }
  }
}

}  // namespace

void paint_polyline(cv::Mat& rgb, const std::vector<Eigen::Vector2d>& points_px, double width_px,
                    const cv::Vec3b& colour) {
  if (rgb.type() != CV_8UC3) throw std::invalid_argument("paint_polyline: image must be CV_8UC3");
  if (!(width_px > 0.0)) throw std::invalid_argument("paint_polyline: width must be positive");
  if (points_px.empty()) return;

  cv::Mat coverage(rgb.size(), CV_32F, cv::Scalar(0.0f));
  const double half_width_px = 0.5 * width_px;
  if (points_px.size() == 1) cover_segment(coverage, points_px[0], points_px[0], half_width_px);
  for (std::size_t i = 1; i < points_px.size(); ++i) {
    cover_segment(coverage, points_px[i - 1], points_px[i], half_width_px);
  }

  for (int row = 0; row < rgb.rows; ++row) {
    const float* c = coverage.ptr<float>(row);
    cv::Vec3b* px = rgb.ptr<cv::Vec3b>(row);
    for (int col = 0; col < rgb.cols; ++col) {
      if (c[col] <= 0.0f) continue;
      for (int ch = 0; ch < 3; ++ch) {
        const float v = px[col][ch] + (colour[ch] - px[col][ch]) * c[col];
        px[col][ch] = cv::saturate_cast<uchar>(v);
      }
    }
  }
}

}  // namespace vpf::sim
