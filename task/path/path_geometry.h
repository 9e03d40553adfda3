#pragma once
// Distances and arc lengths on a path polyline: the "distance to the path" of the reward
// (paper Eq. 10) and the progress along the path that an episode tracks.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "task/path/path.h"

namespace vpf::task {

// Total polyline length (sum of the segment lengths).
double path_length_m(const Path& path);

// The point of the path nearest to a query point.
struct PathProjection {
  double distance_m = 0.0;        // Euclidean, in the workbench plane (paper Eq. 10)
  double arc_length_m = 0.0;      // from the first waypoint to closest_point_m, along the path
  std::size_t segment_index = 0;  // the nearest point lies on waypoints [i, i+1]
  Eigen::Vector2d closest_point_m = Eigen::Vector2d::Zero();
  // Unit direction of travel ("+x" order) of that segment; for a zero-length segment,
  // that of the nearest non-degenerate segment before it (else after it).
  Eigen::Vector2d tangent = Eigen::Vector2d::UnitX();
};

// A path prepared for many queries: cumulative arc lengths and segment directions are
// computed once. Queries are a brute-force pass over the segments (about 1 µs for the
// 362-waypoint training path), plenty for thousands of steps per second; no spatial index
// is needed at these sizes. Holds its own copy of the waypoints. Ties (a point equally near
// two segments, e.g. beyond a corner) go to the earlier segment.
class PathIndex {
 public:
  // Requires at least 2 waypoints (std::invalid_argument otherwise).
  explicit PathIndex(const Path& path);

  // Nearest point over the whole path: distance to the path, independent of time
  // (paper §5: the paper's path is time-independent).
  PathProjection project(const Eigen::Vector2d& point_m) const;

  // Nearest point over the stretch of path with arc length within
  // [previous_arc_length_m - window_m, previous_arc_length_m + window_m] (clipped to the
  // path; previous_arc_length_m is clamped to [0, length]). For paths that come back close
  // to themselves: progress moves on continuously instead of jumping to another branch.
  // Throws std::invalid_argument if window_m < 0 or an argument is NaN.
  PathProjection project_near(const Eigen::Vector2d& point_m, double previous_arc_length_m, double window_m) const;

  // The path point at a given arc length (clamped to [0, length]) and its direction of
  // travel: where an expert should be after moving along the path.
  Eigen::Vector2d point_at(double arc_length_m) const;
  Eigen::Vector2d tangent_at(double arc_length_m) const;

  double length_m() const { return cumulative_m_.back(); }
  std::size_t segment_count() const { return waypoints_m_.size() - 1; }
  const std::vector<Eigen::Vector2d>& waypoints_m() const { return waypoints_m_; }
  // cumulative_arc_length_m()[i] = arc length at waypoint i; [0] = 0.
  const std::vector<double>& cumulative_arc_length_m() const { return cumulative_m_; }

 private:
  // Nearest point of segment i restricted to parameters [t_min, t_max] within [0, 1].
  PathProjection project_on_segment(std::size_t i, const Eigen::Vector2d& point_m, double t_min, double t_max) const;
  std::size_t segment_at(double arc_length_m) const;

  std::vector<Eigen::Vector2d> waypoints_m_;
  std::vector<double> cumulative_m_;
  std::vector<double> segment_length_m_;
  std::vector<Eigen::Vector2d> tangents_;
};

// Where a pose is relative to the path [ours: the state an asymmetric critic sees, vpf/path_state].
// The nearest point is searched around the arc length reached so far (as progress is), so the
// offset on a path that comes back near itself belongs to the stretch being followed.
struct PathRelativePose {
  double lateral_offset_m = 0;   // signed distance to that point: + left of the direction of travel
  double heading_error_rad = 0;  // heading - direction of travel there, wrapped to (-pi, pi]
  double to_go_m = 0;            // path length - reached arc length
  double progress = 0;           // reached arc length / path length (1 for a zero-length path)
};
PathRelativePose relative_to_path(const PathIndex& index, const Eigen::Vector2d& position_m, double heading_rad,
                                  double reached_arc_length_m, double window_m);

// One-off queries; build a PathIndex instead when projecting onto the same path repeatedly.
PathProjection project_onto_path(const Path& path, const Eigen::Vector2d& point_m);
PathProjection project_onto_path_near(const Path& path, const Eigen::Vector2d& point_m, double previous_arc_length_m,
                                      double window_m);

}  // namespace vpf::task
