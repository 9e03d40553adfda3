#include "task/path/curve_builder.h"

#include <cmath>
#include <stdexcept>

namespace vpf::task {

CurveBuilder::CurveBuilder(const Eigen::Vector2d& start_m, double heading_rad)
    : position_m_(start_m), heading_rad_(heading_rad) {}

Eigen::Vector2d CurveBuilder::point_on(const Segment& s, double at_m) {
  const Eigen::Vector2d along(std::cos(s.heading_rad), std::sin(s.heading_rad));
  if (s.curvature_per_m == 0) return s.start_m + along * at_m;
  const double r = 1.0 / s.curvature_per_m;  // signed: positive turns left
  const Eigen::Vector2d left(-along.y(), along.x());
  const Eigen::Vector2d centre = s.start_m + left * r;
  const double angle = s.heading_rad - M_PI / 2 + at_m * s.curvature_per_m;
  return centre + std::abs(r) * Eigen::Vector2d(std::cos(angle), std::sin(angle)) * (r > 0 ? 1.0 : -1.0);
}

CurveBuilder& CurveBuilder::line(double length_m) {
  if (!(length_m > 0)) throw std::invalid_argument("CurveBuilder::line: length must be > 0");
  segments_.push_back({position_m_, heading_rad_, length_m, 0.0});
  position_m_ = point_on(segments_.back(), length_m);
  return *this;
}

CurveBuilder& CurveBuilder::arc(double radius_m, double sweep_rad) {
  if (!(radius_m > 0) || sweep_rad == 0) throw std::invalid_argument("CurveBuilder::arc: radius > 0, sweep != 0");
  const double curvature = (sweep_rad > 0 ? 1.0 : -1.0) / radius_m;
  segments_.push_back({position_m_, heading_rad_, std::abs(sweep_rad) * radius_m, curvature});
  position_m_ = point_on(segments_.back(), segments_.back().length_m);
  heading_rad_ += sweep_rad;
  return *this;
}

CurveBuilder& CurveBuilder::rounded_line_to(const Eigen::Vector2d& point_m, double corner_radius_m) {
  // Turn on the circle of the corner radius until the tangent points at the target.
  for (int i = 0; i < 2; ++i) {  // the target direction changes a little while turning
    const Eigen::Vector2d to = point_m - position_m_;
    double turn = std::atan2(to.y(), to.x()) - heading_rad_;
    turn = std::remainder(turn, 2 * M_PI);
    if (std::abs(turn) > 1e-6) arc(corner_radius_m, turn);
  }
  const Eigen::Vector2d to = point_m - position_m_;
  if (to.norm() > 1e-9) {
    heading_rad_ = std::atan2(to.y(), to.x());
    line(to.norm());
  }
  return *this;
}

std::vector<Eigen::Vector2d> CurveBuilder::sample(double spacing_m) const {
  if (!(spacing_m > 0)) throw std::invalid_argument("CurveBuilder::sample: spacing must be > 0");
  double total_m = 0;
  for (const Segment& s : segments_) total_m += s.length_m;
  const int steps = std::max(1, static_cast<int>(std::round(total_m / spacing_m)));
  std::vector<Eigen::Vector2d> points;
  size_t index = 0;
  double segment_start_m = 0;
  for (int i = 0; i <= steps; ++i) {
    const double at_m = total_m * i / steps;
    while (index + 1 < segments_.size() && at_m > segment_start_m + segments_[index].length_m) {
      segment_start_m += segments_[index].length_m;
      ++index;
    }
    points.push_back(point_on(segments_[index], std::min(at_m - segment_start_m, segments_[index].length_m)));
  }
  return points;
}

}  // namespace vpf::task
