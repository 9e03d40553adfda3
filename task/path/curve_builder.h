#pragma once
// Paths drawn like a pen plotter: straight lines and circular arcs joined tangentially,
// then sampled at a fixed arc-length spacing. For the "beyond the paper" test paths
// (extra_paths.h): shapes that turn back on themselves, which y = f(x) cannot.

#include <vector>

#include <Eigen/Core>

namespace vpf::task {

class CurveBuilder {
 public:
  // Starts at `start_m`, heading `heading_rad` (0 = +x, counter-clockwise positive).
  CurveBuilder(const Eigen::Vector2d& start_m, double heading_rad);

  CurveBuilder& line(double length_m);
  // A turn of `sweep_rad` (positive: left, counter-clockwise) on a circle of `radius_m`.
  CurveBuilder& arc(double radius_m, double sweep_rad);
  // Straight to `point_m`, turning on the spot first would be a corner: instead, arc with
  // `corner_radius_m` from the current heading onto the line to the point, then go there.
  CurveBuilder& rounded_line_to(const Eigen::Vector2d& point_m, double corner_radius_m);

  // Points every `spacing_m` of arc length, first and last point included.
  std::vector<Eigen::Vector2d> sample(double spacing_m) const;
  Eigen::Vector2d position_m() const { return position_m_; }
  double heading_rad() const { return heading_rad_; }

 private:
  struct Segment {
    Eigen::Vector2d start_m;
    double heading_rad, length_m, curvature_per_m;  // curvature 0: a line
  };
  static Eigen::Vector2d point_on(const Segment& s, double at_m);

  std::vector<Segment> segments_;
  Eigen::Vector2d position_m_;
  double heading_rad_;
};

}  // namespace vpf::task
