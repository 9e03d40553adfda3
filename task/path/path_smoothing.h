#pragma once
// Reshaping a path's waypoints: equal arc-length resampling and least-squares smoothing.
// Both keep the first and last waypoint exactly, so a path still starts and ends where it
// was drawn.

#include "task/path/path.h"

namespace vpf::task {

// Waypoints at equal arc length along the polyline, about spacing_m apart: the length is
// divided into round(length / spacing_m) (at least 1) equal steps, so the actual spacing is
// within a factor 2/3..2 of the request and usually much closer. New points lie on the old
// polyline, so the drawn line keeps its shape; a corner between two new points is cut
// (a chord across it is shorter than spacing_m). Keeps the name. A path of fewer than two
// points, or of zero length, comes back as its first point alone.
// Throws std::invalid_argument unless spacing_m > 0 and finite.
Path resample_path(const Path& path, double spacing_m);

// Smoothed waypoints p minimising
//   sum_i |p_i - w_i|^2 + smoothing_weight * sum_i |p_{i-1} - 2 p_i + p_{i+1}|^2
// over the interior points (w = the given waypoints; p_0 and p_{n-1} pinned to w). The
// second differences are per waypoint, so the weight's effect depends on the spacing:
// resample first for a spacing-independent result. The normal equations are one sparse
// banded system (I + weight D'D), factorised once by CHOLMOD and solved for the x and y
// columns together; 2000 waypoints take about a millisecond. Weight 0 returns the path
// unchanged; paths of fewer than three waypoints come back unchanged. Keeps the name.
// Throws std::invalid_argument unless smoothing_weight >= 0 and finite, std::runtime_error
// if CHOLMOD fails (out of memory).
Path smooth_path(const Path& path, double smoothing_weight);

}  // namespace vpf::task
