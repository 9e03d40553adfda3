#include "task/path/builtin_paths.h"

#include "task/path/extra_paths.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "task/path/path_pieces.h"

namespace vpf::task {

namespace {

// Counts from the paper (paper §3).
constexpr std::size_t kTrainingSteps = 361;  // 362 waypoints
constexpr std::size_t kTestSteps = 145;      // 146 waypoints

// Test path extents (paper §3: 920 mm in x, 760 mm in y), centred on the workbench.
constexpr double kTestHalfWidth_m = 0.46;
constexpr double kTestHalfHeight_m = 0.38;

}  // namespace

std::vector<PieceCurve> builtin_training_pieces() {
  // Laid out as relative moves of a pen. Signs of sine amplitudes are "to the left of the
  // direction of travel". Row ends stay at |x| <= 0.42 m except after the slanted connector.
  PieceChain chain(Eigen::Vector2d(-0.42, 0.34));
  // Row 1, +x, around y = 0.34: straight, one sine period, a gentle ramp down.
  chain.line(0.28, 0.0)
      .sine(0.28, 0.0, 0.035, 2)
      .line(0.28, -0.04)
      // Connector: straight down, a right-angle corner at each end.
      .line(0.0, -0.13)
      // Row 2, -x, around y = 0.17: 1.5 sine periods, then a "^" of two 11° ramps.
      .sine(-0.42, 0.0, 0.03, 3)
      .line(-0.21, 0.04)
      .line(-0.21, -0.04)
      // Connector: a half-sine U-turn bulging 5 cm out to x = -0.47.
      .sine(0.0, -0.17, -0.05, 1)
      // Row 3, +x, around y = 0: straight, 1.5 steep sine periods (40°), ramp down.
      .line(0.20, 0.0)
      .sine(0.44, 0.0, 0.04, 3)
      .line(0.20, -0.04)
      // Connector: slanted out and down, then a sharp 111° turn into row 4.
      .line(0.05, -0.13)
      // Row 4, -x, around y = -0.17: straight, one long sine period.
      .line(-0.30, 0.0)
      .sine(-0.59, 0.0, 0.04, 2)
      // Connector: straight down.
      .line(0.0, -0.17)
      // Row 5, +x, around y = -0.34: 2.5 sine periods across the whole bench.
      .sine(0.84, 0.0, 0.03, 5);
  return chain.pieces();
}

Path builtin_training_path() { return Path{"train", sample_pieces(builtin_training_pieces(), kTrainingSteps)}; }

std::vector<PieceCurve> builtin_test_pieces() {
  constexpr double x0 = -kTestHalfWidth_m, x1 = -0.28, x2 = -0.08, x3 = 0.12, x4 = 0.30, x5 = kTestHalfWidth_m;
  constexpr double ramp_slope = 0.5;
  // Where each piece starts in y; every piece is written to end where the next one starts.
  constexpr double y0 = -kTestHalfHeight_m;
  constexpr double y1 = y0 + ramp_slope * (x1 - x0);  // -0.29
  constexpr double y2 = y1 + ramp_slope * (x2 - x1);  // -0.19
  constexpr double smoothstep_rise_m = 0.25;
  constexpr double y3 = y2 + smoothstep_rise_m;  // 0.06, the arc starts and ends here
  constexpr double y5 = kTestHalfHeight_m;

  const double sine_amplitude_m = 0.04;
  const double sine_period_m = x2 - x1;
  const double arc_radius_m = 0.12;
  const double arc_centre_x = 0.5 * (x3 + x4);
  const double arc_half_chord = 0.5 * (x4 - x3);
  const double arc_centre_y = y3 - std::sqrt(arc_radius_m * arc_radius_m - arc_half_chord * arc_half_chord);
  const double tanh_centre_x = 0.5 * (x4 + x5);
  const double tanh_gain_per_m = 25.0;
  const double tanh_edge = std::tanh(tanh_gain_per_m * (x5 - tanh_centre_x));

  return {
      graph_piece(x0, x1, [=](double x) { return y0 + ramp_slope * (x - x0); }),
      graph_piece(x1, x2,
                  [=](double x) {
                    return y1 + ramp_slope * (x - x1) +
                           sine_amplitude_m * std::sin(2.0 * std::numbers::pi * (x - x1) / sine_period_m);
                  }),
      graph_piece(x2, x3,
                  [=](double x) {
                    const double u = (x - x2) / (x3 - x2);
                    return y2 + smoothstep_rise_m * u * u * (3.0 - 2.0 * u);
                  }),
      graph_piece(x3, x4,
                  [=](double x) {
                    const double dx = x - arc_centre_x;
                    // max(): at the chord ends the radicand may round to a hair below zero
                    return arc_centre_y + std::sqrt(std::max(0.0, arc_radius_m * arc_radius_m - dx * dx));
                  }),
      graph_piece(x4, x5,
                  [=](double x) {
                    const double s = std::tanh(tanh_gain_per_m * (x - tanh_centre_x));
                    return y3 + (y5 - y3) * (s + tanh_edge) / (2.0 * tanh_edge);
                  }),
  };
}

Path builtin_test_path() {
  Path path{"test", sample_pieces(builtin_test_pieces(), kTestSteps)};
  // The extents are part of the specification: pin the two corners exactly rather than
  // trusting tanh and the subtraction above to round to them.
  path.waypoints_m.front() = Eigen::Vector2d(-kTestHalfWidth_m, -kTestHalfHeight_m);
  path.waypoints_m.back() = Eigen::Vector2d(kTestHalfWidth_m, kTestHalfHeight_m);
  return path;
}

std::vector<std::string> builtin_path_names() {
  std::vector<std::string> names = {"train", "test"};
  for (const std::string& n : extra_path_names()) names.push_back(n);
  return names;
}

Path builtin_path(const std::string& name) {
  if (name == "train") return builtin_training_path();
  if (name == "test") return builtin_test_path();
  for (const std::string& n : extra_path_names())
    if (name == n) return extra_path(name);
  std::string valid;
  for (const std::string& n : builtin_path_names()) valid += (valid.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown built-in path '" + name + "'; valid names: " + valid);
}

}  // namespace vpf::task
