#include "task/path/extra_paths.h"

#include <cmath>
#include <stdexcept>

#include "task/path/curve_builder.h"

namespace vpf::task {
namespace {

std::vector<Eigen::Vector2d> uturn() {
  CurveBuilder b({-0.40, 0.30}, 0.0);
  b.line(0.70).arc(0.07, -M_PI).line(0.60).arc(0.10, M_PI).line(0.55).arc(0.05, -M_PI).line(0.60);
  return b.sample(kExtraPathSpacingM);
}

// r(phi) = r0 - pitch * phi / (2 pi), sampled densely and then at equal arc lengths.
std::vector<Eigen::Vector2d> spiral() {
  constexpr double r0_m = 0.36, r1_m = 0.17, pitch_m = 0.19;
  const double phi_end = (r0_m - r1_m) / pitch_m * 2 * M_PI;
  std::vector<Eigen::Vector2d> dense;
  for (double phi = 0; phi <= phi_end; phi += 1e-3) {
    const double r = r0_m - pitch_m * phi / (2 * M_PI);
    dense.push_back({r * std::cos(phi), r * std::sin(phi)});  // counter-clockwise, inwards
  }
  std::vector<Eigen::Vector2d> out{dense.front()};
  double carried_m = 0;
  for (size_t i = 1; i < dense.size(); ++i) {
    carried_m += (dense[i] - dense[i - 1]).norm();
    if (carried_m >= kExtraPathSpacingM) {
      out.push_back(dense[i]);
      carried_m = 0;
    }
  }
  return out;
}

std::vector<Eigen::Vector2d> sarcs() {
  CurveBuilder b({-0.40, 0.0}, M_PI / 2);
  b.arc(0.10, -M_PI).arc(0.07, M_PI).arc(0.05, -M_PI).arc(0.08, M_PI).arc(0.10, -M_PI);
  return b.sample(kExtraPathSpacingM);
}

std::vector<Eigen::Vector2d> corners() {
  constexpr double r = 0.03;
  CurveBuilder b({-0.42, -0.30}, 0.0);
  b.line(0.27)
      .rounded_line_to({-0.15, -0.05}, r)
      .rounded_line_to({0.10, -0.05}, r)
      .rounded_line_to({0.25, 0.25}, r)
      .rounded_line_to({0.42, 0.25}, r);
  return b.sample(kExtraPathSpacingM);
}

}  // namespace

std::vector<std::string> extra_path_names() { return {"uturn", "spiral", "sarcs", "corners"}; }

Path extra_path(const std::string& name) {
  if (name == "uturn") return {name, uturn()};
  if (name == "spiral") return {name, spiral()};
  if (name == "sarcs") return {name, sarcs()};
  if (name == "corners") return {name, corners()};
  throw std::invalid_argument("unknown extra path '" + name + "'");
}

}  // namespace vpf::task
