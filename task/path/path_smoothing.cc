#include "task/path/path_smoothing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <cholmod.h>

namespace vpf::task {

namespace {

// One CHOLMOD workspace, started and finished with the scope.
class CholmodCommon {
 public:
  CholmodCommon() {
    cholmod_start(&common_);
    // The smoothing matrix is banded (pentadiagonal) in waypoint order: the natural
    // ordering has no fill-in, so skip AMD/METIS and the supernodal machinery.
    common_.nmethods = 1;
    common_.method[0].ordering = CHOLMOD_NATURAL;
    common_.postorder = 0;
    common_.supernodal = CHOLMOD_SIMPLICIAL;
    common_.print = 0;  // we report failures ourselves, as exceptions
  }
  ~CholmodCommon() { cholmod_finish(&common_); }
  CholmodCommon(const CholmodCommon&) = delete;
  CholmodCommon& operator=(const CholmodCommon&) = delete;

  cholmod_common* get() { return &common_; }

  // CHOLMOD signals failure by a null result and common.status.
  void check(const void* result, const char* what) const {
    if (result == nullptr || common_.status < CHOLMOD_OK || common_.status == CHOLMOD_NOT_POSDEF) {
      throw std::runtime_error(std::string("smooth_path: CHOLMOD ") + what + " failed (status " +
                               std::to_string(common_.status) + ")");
    }
  }

 private:
  cholmod_common common_;
};

// Owns one CHOLMOD object and frees it with its cholmod_free_* function.
template <typename T, int (*Free)(T**, cholmod_common*)>
class CholmodPtr {
 public:
  CholmodPtr(T* object, CholmodCommon& common) : object_(object), common_(common) {}
  ~CholmodPtr() {
    if (object_ != nullptr) Free(&object_, common_.get());
  }
  CholmodPtr(const CholmodPtr&) = delete;
  CholmodPtr& operator=(const CholmodPtr&) = delete;

  T* get() const { return object_; }
  T* operator->() const { return object_; }

 private:
  T* object_;
  CholmodCommon& common_;
};

using Triplet = CholmodPtr<cholmod_triplet, cholmod_free_triplet>;
using Sparse = CholmodPtr<cholmod_sparse, cholmod_free_sparse>;
using Factor = CholmodPtr<cholmod_factor, cholmod_free_factor>;
using Dense = CholmodPtr<cholmod_dense, cholmod_free_dense>;

}  // namespace

Path resample_path(const Path& path, double spacing_m) {
  if (!(spacing_m > 0.0) || !std::isfinite(spacing_m)) {
    throw std::invalid_argument("resample_path: spacing_m must be > 0 and finite, got " + std::to_string(spacing_m));
  }
  const auto& w = path.waypoints_m;
  Path out{path.name, {}};
  if (w.empty()) return out;
  double length_m = 0.0;
  for (std::size_t i = 1; i < w.size(); ++i) length_m += (w[i] - w[i - 1]).norm();
  out.waypoints_m.push_back(w.front());
  if (w.size() < 2 || length_m <= 0.0) return out;

  const double steps = std::max(1.0, std::round(length_m / spacing_m));
  const double step_m = length_m / steps;
  const auto step_count = static_cast<std::size_t>(steps);
  out.waypoints_m.reserve(step_count + 1);
  // Walk the segments once; `start_m` is the arc length at w[segment].
  std::size_t segment = 0;
  double start_m = 0.0;
  for (std::size_t j = 1; j < step_count; ++j) {
    const double target_m = step_m * static_cast<double>(j);
    double segment_m = (w[segment + 1] - w[segment]).norm();
    while (start_m + segment_m < target_m && segment + 2 < w.size()) {
      start_m += segment_m;
      ++segment;
      segment_m = (w[segment + 1] - w[segment]).norm();
    }
    const double t = segment_m > 0.0 ? std::clamp((target_m - start_m) / segment_m, 0.0, 1.0) : 0.0;
    out.waypoints_m.push_back(w[segment] + t * (w[segment + 1] - w[segment]));
  }
  out.waypoints_m.push_back(w.back());  // exactly, not by accumulated arc length
  return out;
}

Path smooth_path(const Path& path, double smoothing_weight) {
  if (!(smoothing_weight >= 0.0) || !std::isfinite(smoothing_weight)) {
    throw std::invalid_argument("smooth_path: smoothing_weight must be >= 0 and finite, got " +
                                std::to_string(smoothing_weight));
  }
  const auto& w = path.waypoints_m;
  const std::size_t n = w.size();
  if (n < 3 || smoothing_weight == 0.0) return path;

  // Unknowns: the interior points 1..n-2, as rows 0..m-1. Normal equations
  //   (I + weight D'D) p = w,
  // D the (n-2) x n second-difference matrix; the pinned end points move to the right side.
  const std::size_t m = n - 2;
  // The matrix is pentadiagonal: accumulate its lower band first, column by column:
  // band[0][u] = A(u, u), band[1][u] = A(u + 1, u), band[2][u] = A(u + 2, u).
  std::vector<double> band[3] = {std::vector<double>(m, 1.0), std::vector<double>(m, 0.0), std::vector<double>(m, 0.0)};
  CholmodCommon common;
  Dense rhs(cholmod_allocate_dense(m, 2, m, CHOLMOD_REAL, common.get()), common);
  common.check(rhs.get(), "allocate_dense");
  auto* b = static_cast<double*>(rhs->x);  // column-major: x column, then y column
  for (std::size_t u = 0; u < m; ++u) {
    b[u] = w[u + 1].x();
    b[m + u] = w[u + 1].y();
  }
  constexpr double kStencil[3] = {1.0, -2.0, 1.0};
  for (std::size_t r = 0; r + 2 < n; ++r) {  // the second difference centred on r + 1
    for (std::size_t ka = 0; ka < 3; ++ka) {
      const std::size_t a = r + ka;               // waypoint index of the row
      if (a == 0 || a == n - 1) continue;         // pinned: no equation of its own
      for (std::size_t kb = 0; kb <= ka; ++kb) {  // lower triangle: column <= row
        const std::size_t c = r + kb;
        const double value = smoothing_weight * kStencil[ka] * kStencil[kb];
        if (c == 0) {
          b[a - 1] -= value * w[c].x();  // the pinned start, moved to the right side
          b[m + a - 1] -= value * w[c].y();
        } else {
          band[ka - kb][c - 1] += value;
        }
      }
      // The pinned end point sits above the diagonal of row a: move it over as well.
      for (std::size_t kb = ka + 1; kb < 3; ++kb) {
        const std::size_t c = r + kb;
        if (c != n - 1) continue;  // interior: the symmetric lower entry was counted
        const double value = smoothing_weight * kStencil[ka] * kStencil[kb];
        b[a - 1] -= value * w[c].x();
        b[m + a - 1] -= value * w[c].y();
      }
    }
  }

  // Lower triangle only (stype -1): CHOLMOD mirrors it.
  Triplet triplet(cholmod_allocate_triplet(m, m, 3 * m, -1, CHOLMOD_REAL, common.get()), common);
  common.check(triplet.get(), "allocate_triplet");
  auto* rows = static_cast<int*>(triplet->i);
  auto* cols = static_cast<int*>(triplet->j);
  auto* values = static_cast<double*>(triplet->x);
  std::size_t entries = 0;
  for (std::size_t u = 0; u < m; ++u) {
    for (std::size_t offset = 0; offset < 3 && u + offset < m; ++offset) {
      rows[entries] = static_cast<int>(u + offset);
      cols[entries] = static_cast<int>(u);
      values[entries] = band[offset][u];
      ++entries;
    }
  }
  triplet->nnz = entries;

  Sparse matrix(cholmod_triplet_to_sparse(triplet.get(), entries, common.get()), common);
  common.check(matrix.get(), "triplet_to_sparse");
  Factor factor(cholmod_analyze(matrix.get(), common.get()), common);
  common.check(factor.get(), "analyze");
  cholmod_factorize(matrix.get(), factor.get(), common.get());
  // I + weight D'D is positive definite; NOT_POSDEF here would be a bug, not bad input.
  common.check(factor.get(), "factorize");
  Dense solution(cholmod_solve(CHOLMOD_A, factor.get(), rhs.get(), common.get()), common);
  common.check(solution.get(), "solve");

  const auto* x = static_cast<const double*>(solution->x);
  const std::size_t stride = solution->d;  // leading dimension: start of the y column
  Path out{path.name, w};
  for (std::size_t u = 0; u < m; ++u) {
    out.waypoints_m[u + 1] = Eigen::Vector2d(x[u], x[stride + u]);
  }
  return out;
}

}  // namespace vpf::task
