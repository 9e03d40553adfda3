#include "task/path/path_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace vpf::task {

double path_length_m(const Path& path) {
  double length_m = 0.0;
  const auto& w = path.waypoints_m;
  for (std::size_t i = 1; i < w.size(); ++i) length_m += (w[i] - w[i - 1]).norm();
  return length_m;
}

PathIndex::PathIndex(const Path& path) : waypoints_m_(path.waypoints_m) {
  if (waypoints_m_.size() < 2) {
    throw std::invalid_argument("PathIndex: path '" + path.name + "' has " + std::to_string(waypoints_m_.size()) +
                                " waypoint(s), needs at least 2");
  }
  const std::size_t segments = waypoints_m_.size() - 1;
  cumulative_m_.assign(waypoints_m_.size(), 0.0);
  segment_length_m_.resize(segments);
  tangents_.assign(segments, Eigen::Vector2d::Zero());
  for (std::size_t i = 0; i < segments; ++i) {
    const Eigen::Vector2d d = waypoints_m_[i + 1] - waypoints_m_[i];
    segment_length_m_[i] = d.norm();
    cumulative_m_[i + 1] = cumulative_m_[i] + segment_length_m_[i];
    if (segment_length_m_[i] > 0.0) tangents_[i] = d / segment_length_m_[i];
  }
  // Duplicate points give zero-length segments: borrow a neighbour's direction, so every
  // projection has a usable tangent.
  for (std::size_t i = 1; i < segments; ++i) {
    if (segment_length_m_[i] == 0.0) tangents_[i] = tangents_[i - 1];
  }
  for (std::size_t i = segments - 1; i-- > 0;) {
    if (tangents_[i].isZero()) tangents_[i] = tangents_[i + 1];
  }
  for (Eigen::Vector2d& t : tangents_) {
    if (t.isZero()) t = Eigen::Vector2d::UnitX();  // every point coincides
  }
}

PathProjection PathIndex::project_on_segment(std::size_t i, const Eigen::Vector2d& point_m, double t_min,
                                             double t_max) const {
  const Eigen::Vector2d& a = waypoints_m_[i];
  const double length = segment_length_m_[i];
  double t = 0.0;
  if (length > 0.0) {
    t = std::clamp(tangents_[i].dot(point_m - a) / length, t_min, t_max);
  }
  PathProjection p;
  p.segment_index = i;
  p.closest_point_m = a + (t * length) * tangents_[i];
  p.distance_m = (point_m - p.closest_point_m).norm();
  p.arc_length_m = cumulative_m_[i] + t * length;
  p.tangent = tangents_[i];
  return p;
}

PathProjection PathIndex::project(const Eigen::Vector2d& point_m) const {
  // Compare squared distances in the loop; build the full answer once, for the winner.
  std::size_t best = 0;
  double best_sq = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < segment_length_m_.size(); ++i) {
    const Eigen::Vector2d& a = waypoints_m_[i];
    const double length = segment_length_m_[i];
    const double along = length > 0.0 ? std::clamp(tangents_[i].dot(point_m - a), 0.0, length) : 0.0;
    const double sq = (point_m - (a + along * tangents_[i])).squaredNorm();
    if (sq < best_sq) {
      best_sq = sq;
      best = i;
    }
  }
  return project_on_segment(best, point_m, 0.0, 1.0);
}

PathProjection PathIndex::project_near(const Eigen::Vector2d& point_m, double previous_arc_length_m,
                                       double window_m) const {
  if (std::isnan(previous_arc_length_m) || std::isnan(window_m) || window_m < 0.0 || point_m.hasNaN()) {
    throw std::invalid_argument("PathIndex::project_near: needs window_m >= 0 and no NaN");
  }
  const double centre_m = std::clamp(previous_arc_length_m, 0.0, length_m());
  const double lo_m = std::max(0.0, centre_m - window_m);
  const double hi_m = std::min(length_m(), centre_m + window_m);
  // Segments [s_i, s_i+1] that overlap [lo, hi].
  const std::size_t first = segment_at(lo_m);
  const std::size_t last = segment_at(hi_m);
  PathProjection best;
  best.distance_m = std::numeric_limits<double>::infinity();
  for (std::size_t i = first; i <= last; ++i) {
    const double length = segment_length_m_[i];
    double t_min = 0.0, t_max = 1.0;
    if (length > 0.0) {
      t_min = std::clamp((lo_m - cumulative_m_[i]) / length, 0.0, 1.0);
      t_max = std::clamp((hi_m - cumulative_m_[i]) / length, 0.0, 1.0);
    }
    const PathProjection candidate = project_on_segment(i, point_m, t_min, t_max);
    if (candidate.distance_m < best.distance_m) best = candidate;
  }
  return best;
}

std::size_t PathIndex::segment_at(double arc_length_m) const {
  // The last segment whose start is at or before arc_length_m (the first one at s = 0).
  const auto it = std::upper_bound(cumulative_m_.begin(), cumulative_m_.end() - 1, arc_length_m);
  const auto index = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - cumulative_m_.begin()) - 1));
  return std::min(index, segment_count() - 1);
}

Eigen::Vector2d PathIndex::point_at(double arc_length_m) const {
  const double s = std::clamp(arc_length_m, 0.0, length_m());
  const std::size_t i = segment_at(s);
  return waypoints_m_[i] + (s - cumulative_m_[i]) * tangents_[i];
}

Eigen::Vector2d PathIndex::tangent_at(double arc_length_m) const {
  return tangents_[segment_at(std::clamp(arc_length_m, 0.0, length_m()))];
}

PathRelativePose relative_to_path(const PathIndex& index, const Eigen::Vector2d& position_m, double heading_rad,
                                  double reached_arc_length_m, double window_m) {
  const PathProjection near = index.project_near(position_m, reached_arc_length_m, window_m);
  const Eigen::Vector2d t = near.tangent, d = position_m - near.closest_point_m;
  PathRelativePose out;
  out.lateral_offset_m = t.x() * d.y() - t.y() * d.x();  // z of t x d: + when d points left of t
  const double e = std::remainder(heading_rad - std::atan2(t.y(), t.x()), 2 * M_PI);  // [-pi, pi]
  out.heading_error_rad = e == -M_PI ? M_PI : e;
  const double reached_m = std::clamp(reached_arc_length_m, 0.0, index.length_m());
  out.to_go_m = index.length_m() - reached_m;
  out.progress = index.length_m() > 0 ? reached_m / index.length_m() : 1.0;
  return out;
}

PathProjection project_onto_path(const Path& path, const Eigen::Vector2d& point_m) {
  return PathIndex(path).project(point_m);
}

PathProjection project_onto_path_near(const Path& path, const Eigen::Vector2d& point_m, double previous_arc_length_m,
                                      double window_m) {
  return PathIndex(path).project_near(point_m, previous_arc_length_m, window_m);
}

}  // namespace vpf::task
