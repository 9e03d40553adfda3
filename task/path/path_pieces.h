#pragma once
// Building blocks for generated paths: a path is a chain of sub-paths ("pieces"), each a
// parametric curve p(t), t in [0, 1], sampled into waypoints at equal arc length.
// The built-in training and test paths (builtin_paths.h) are made of these; a path
// generator (random paths, other layouts) can reuse them.

#include <cstddef>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace vpf::task {

// A sub-path: p(0) is where it starts, p(1) where it ends, both in workbench metres.
using PieceCurve = std::function<Eigen::Vector2d(double t)>;

// Straight segment from `from_m` to `to_m` (a "linear function" sub-path).
PieceCurve line_piece(const Eigen::Vector2d& from_m, const Eigen::Vector2d& to_m);

// A sine wave riding on the straight baseline from `from_m` to `to_m`: offset
// amplitude_m * sin(pi * half_periods * t) to the left of the baseline (negative amplitude
// = to the right). A whole number of half periods makes it end exactly on `to_m`, so the
// next piece joins without a gap. Requires from != to and half_periods >= 1.
PieceCurve sine_piece(const Eigen::Vector2d& from_m, const Eigen::Vector2d& to_m, double amplitude_m, int half_periods);

// The graph of y = y_of_x_m(x) for x from x_from_m to x_to_m (either way round), for
// paths written as functions y = f(x) like the paper's test path.
PieceCurve graph_piece(double x_from_m, double x_to_m, std::function<double(double)> y_of_x_m);

// Arc length of one piece, by a dense polyline (`subdivisions` chords).
double piece_length_m(const PieceCurve& piece, int subdivisions = 4096);

// Samples a chain of pieces into exactly total_steps + 1 waypoints.
// Every junction between pieces is a waypoint, so corners stay sharp; inside a piece the
// waypoints are equally spaced in arc length. Steps are shared between pieces in proportion
// to their lengths (largest remainder, at least one each), so the spacing is about the same
// everywhere: total length / total_steps. Throws std::invalid_argument if a piece does not
// start where the previous one ended (more than 1 µm away), or total_steps < pieces.size().
std::vector<Eigen::Vector2d> sample_pieces(const std::vector<PieceCurve>& pieces, std::size_t total_steps);

// A pen that draws pieces one after the other, each starting where the last one ended;
// used to lay out the training path as relative moves.
class PieceChain {
 public:
  explicit PieceChain(const Eigen::Vector2d& start_m) : end_m_(start_m) {}

  // Straight move by (dx_m, dy_m).
  PieceChain& line(double dx_m, double dy_m);
  // Sine wave over the baseline (dx_m, dy_m); see sine_piece for the sign of the amplitude.
  PieceChain& sine(double dx_m, double dy_m, double amplitude_m, int half_periods);

  const Eigen::Vector2d& end_m() const { return end_m_; }
  const std::vector<PieceCurve>& pieces() const { return pieces_; }

 private:
  Eigen::Vector2d end_m_;
  std::vector<PieceCurve> pieces_;
};

}  // namespace vpf::task
