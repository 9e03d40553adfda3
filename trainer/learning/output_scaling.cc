#include "trainer/learning/output_scaling.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pipeline/errors.h"

namespace vpf::trainer {
namespace {

const char* kNames[OutputScaling::kDims] = {"dx_m", "dy_m"};

}  // namespace

OutputScaling OutputScaling::fit(const std::vector<Vec>& labels_m) {
  if (labels_m.empty()) throw InputError("output scaling (Eq. 1-2): no training labels");
  OutputScaling s;
  const double n = static_cast<double>(labels_m.size());
  for (int d = 0; d < kDims; ++d) {
    double sum = 0;
    for (const Vec& y : labels_m) {
      if (!std::isfinite(y[d]))
        throw InputError(std::string("output scaling (Eq. 1-2): non-finite label ") + kNames[d]);
      sum += y[d];
    }
    s.mean_m_[d] = sum / n;
    double squares = 0;
    for (const Vec& y : labels_m) squares += (y[d] - s.mean_m_[d]) * (y[d] - s.mean_m_[d]);
    s.sd_m_[d] = std::sqrt(squares / n);
    if (!(s.sd_m_[d] > 0))
      throw InputError(std::string("output scaling (Eq. 1-2): every label has the same ") + kNames[d] +
                       "; the data set cannot teach that component");
    double lo = INFINITY, hi = -INFINITY;
    for (const Vec& y : labels_m) {
      const double standard = (y[d] - s.mean_m_[d]) / s.sd_m_[d];
      lo = std::min(lo, standard);
      hi = std::max(hi, standard);
    }
    s.s_min_[d] = lo;
    s.s_max_[d] = hi;
  }
  s.fitted_ = true;
  return s;
}

OutputScaling OutputScaling::from_values(const std::vector<double>& v) {
  if (v.size() != 4 * kDims)
    throw InputError("output scaling: expected " + std::to_string(4 * kDims) + " values, got " +
                     std::to_string(v.size()));
  OutputScaling s;
  for (int d = 0; d < kDims; ++d) {
    s.mean_m_[d] = v[4 * d];
    s.sd_m_[d] = v[4 * d + 1];
    s.s_min_[d] = v[4 * d + 2];
    s.s_max_[d] = v[4 * d + 3];
    const bool valid = std::isfinite(s.mean_m_[d]) && std::isfinite(s.sd_m_[d]) && s.sd_m_[d] > 0 &&
                       std::isfinite(s.s_min_[d]) && std::isfinite(s.s_max_[d]) && s.s_max_[d] > s.s_min_[d];
    if (!valid) throw InputError(std::string("output scaling: invalid statistics for ") + kNames[d]);
  }
  s.fitted_ = true;
  return s;
}

OutputScaling::Vec OutputScaling::forward(const Vec& y) const {
  Vec n{};
  for (int d = 0; d < kDims; ++d) {
    const double standard = (y[d] - mean_m_[d]) / sd_m_[d];
    n[d] = 2.0 * (standard - s_min_[d]) / (s_max_[d] - s_min_[d]) - 1.0;
  }
  return n;
}

OutputScaling::Vec OutputScaling::inverse(const Vec& n) const {
  Vec y{};
  for (int d = 0; d < kDims; ++d) {
    const double standard = s_min_[d] + (n[d] + 1.0) * 0.5 * (s_max_[d] - s_min_[d]);
    y[d] = mean_m_[d] + standard * sd_m_[d];
  }
  return y;
}

double OutputScaling::metres_per_unit(int d) const { return 0.5 * (s_max_[d] - s_min_[d]) * sd_m_[d]; }

std::vector<double> OutputScaling::to_values() const {
  std::vector<double> v;
  for (int d = 0; d < kDims; ++d) v.insert(v.end(), {mean_m_[d], sd_m_[d], s_min_[d], s_max_[d]});
  return v;
}

std::string OutputScaling::describe() const {
  std::string out;
  char line[160];
  for (int d = 0; d < kDims; ++d) {
    std::snprintf(line, sizeof line, "%s%s: mean %.6g m, sd %.6g m, standardised range [%.4f, %.4f]", d ? "; " : "",
                  kNames[d], mean_m_[d], sd_m_[d], s_min_[d], s_max_[d]);
    out += line;
  }
  return out;
}

}  // namespace vpf::trainer
