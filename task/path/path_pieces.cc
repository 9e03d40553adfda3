#include "task/path/path_pieces.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace vpf::task {

namespace {

constexpr int kTableSubdivisions = 4096;  // chords per piece for the arc-length table
constexpr double kJoinTolerance_m = 1e-6;

// Cumulative arc length at t = k / subdivisions, k = 0..subdivisions.
std::vector<double> arc_length_table(const PieceCurve& piece, int subdivisions) {
  std::vector<double> s(static_cast<std::size_t>(subdivisions) + 1, 0.0);
  Eigen::Vector2d previous = piece(0.0);
  for (int k = 1; k <= subdivisions; ++k) {
    const Eigen::Vector2d p = piece(static_cast<double>(k) / subdivisions);
    s[static_cast<std::size_t>(k)] = s[static_cast<std::size_t>(k) - 1] + (p - previous).norm();
    previous = p;
  }
  return s;
}

// Inverse of the table: the t at which the arc length reaches s_m (linear between entries).
double parameter_at(const std::vector<double>& table, double s_m) {
  const auto it = std::lower_bound(table.begin(), table.end(), s_m);
  if (it == table.begin()) return 0.0;
  if (it == table.end()) return 1.0;
  const auto k = static_cast<double>(it - table.begin());
  const double s_hi = *it;
  const double s_lo = *(it - 1);
  const double fraction = s_hi > s_lo ? (s_m - s_lo) / (s_hi - s_lo) : 0.0;
  return (k - 1.0 + fraction) / (static_cast<double>(table.size()) - 1.0);
}

}  // namespace

PieceCurve line_piece(const Eigen::Vector2d& from_m, const Eigen::Vector2d& to_m) {
  return [from_m, to_m](double t) -> Eigen::Vector2d {
    if (t >= 1.0) return to_m;  // exact end, so the next piece joins without rounding
    return from_m + t * (to_m - from_m);
  };
}

PieceCurve sine_piece(const Eigen::Vector2d& from_m, const Eigen::Vector2d& to_m, double amplitude_m,
                      int half_periods) {
  const Eigen::Vector2d baseline = to_m - from_m;
  if (baseline.norm() <= 0.0) throw std::invalid_argument("sine_piece: from and to coincide");
  if (half_periods < 1) throw std::invalid_argument("sine_piece: half_periods must be >= 1");
  const Eigen::Vector2d left = Eigen::Vector2d(-baseline.y(), baseline.x()).normalized();
  const double omega = std::numbers::pi * half_periods;
  return [from_m, to_m, baseline, left, amplitude_m, omega](double t) -> Eigen::Vector2d {
    if (t >= 1.0) return to_m;  // sin(pi n) is only ~1e-16: end exactly on the baseline
    return from_m + t * baseline + amplitude_m * std::sin(omega * t) * left;
  };
}

PieceCurve graph_piece(double x_from_m, double x_to_m, std::function<double(double)> y_of_x_m) {
  return [x_from_m, x_to_m, f = std::move(y_of_x_m)](double t) -> Eigen::Vector2d {
    const double x = t >= 1.0 ? x_to_m : x_from_m + t * (x_to_m - x_from_m);
    return {x, f(x)};
  };
}

double piece_length_m(const PieceCurve& piece, int subdivisions) {
  return arc_length_table(piece, subdivisions).back();
}

std::vector<Eigen::Vector2d> sample_pieces(const std::vector<PieceCurve>& pieces, std::size_t total_steps) {
  if (pieces.empty()) throw std::invalid_argument("sample_pieces: no pieces");
  if (total_steps < pieces.size()) {
    throw std::invalid_argument("sample_pieces: " + std::to_string(total_steps) + " steps cannot cover " +
                                std::to_string(pieces.size()) + " pieces (need at least one step each)");
  }
  std::vector<std::vector<double>> tables;
  tables.reserve(pieces.size());
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (k > 0 && (pieces[k](0.0) - pieces[k - 1](1.0)).norm() > kJoinTolerance_m) {
      throw std::invalid_argument("sample_pieces: piece " + std::to_string(k) + " does not start where piece " +
                                  std::to_string(k - 1) + " ends");
    }
    tables.push_back(arc_length_table(pieces[k], kTableSubdivisions));
    if (tables.back().back() < kJoinTolerance_m) {
      throw std::invalid_argument("sample_pieces: piece " + std::to_string(k) + " has zero length");
    }
  }

  // Share the steps out one at a time to the piece whose spacing is currently the widest
  // (D'Hondt): the spacing ends up as even across pieces as whole step counts allow.
  std::vector<std::size_t> steps(pieces.size(), 1);
  for (std::size_t given = pieces.size(); given < total_steps; ++given) {
    std::size_t widest = 0;
    for (std::size_t k = 1; k < pieces.size(); ++k) {
      const double spacing_k = tables[k].back() / static_cast<double>(steps[k]);
      const double spacing_w = tables[widest].back() / static_cast<double>(steps[widest]);
      if (spacing_k > spacing_w) widest = k;
    }
    ++steps[widest];
  }

  std::vector<Eigen::Vector2d> waypoints;
  waypoints.reserve(total_steps + 1);
  waypoints.push_back(pieces.front()(0.0));
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const double length_m = tables[k].back();
    for (std::size_t j = 1; j <= steps[k]; ++j) {
      const double t = j == steps[k]
                           ? 1.0
                           : parameter_at(tables[k], length_m * static_cast<double>(j) / static_cast<double>(steps[k]));
      waypoints.push_back(pieces[k](t));
    }
  }
  return waypoints;
}

PieceChain& PieceChain::line(double dx_m, double dy_m) {
  const Eigen::Vector2d to = end_m_ + Eigen::Vector2d(dx_m, dy_m);
  pieces_.push_back(line_piece(end_m_, to));
  end_m_ = to;
  return *this;
}

PieceChain& PieceChain::sine(double dx_m, double dy_m, double amplitude_m, int half_periods) {
  const Eigen::Vector2d to = end_m_ + Eigen::Vector2d(dx_m, dy_m);
  pieces_.push_back(sine_piece(end_m_, to, amplitude_m, half_periods));
  end_m_ = to;
  return *this;
}

}  // namespace vpf::task
