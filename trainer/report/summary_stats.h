#pragma once
// Summary statistics of one sample, the rows of paper Table IV: mean ± SD, min–max,
// median and IQR.
//
// Quantiles [ours: the paper does not say which definition it used]: linear
// interpolation between order statistics, Hyndman & Fan type 7 (the default of R's
// quantile() and NumPy's percentile()): with the sample sorted x[0] <= ... <= x[n-1],
//   Q(p) = x[j] + (h - j) (x[j+1] - x[j]),  h = (n - 1) p,  j = floor(h).
// IQR = Q(0.75) - Q(0.25). SD is the sample standard deviation (divisor n - 1).

#include <cstddef>
#include <vector>

namespace vpf::report {

struct Summary {
  std::size_t n = 0;
  // NaN where undefined: every field for an empty sample, sd for a single value.
  double mean, sd, min, max, median, iqr;
};

// Throws std::invalid_argument for a non-finite value (a NaN would silently poison
// every statistic) or p outside [0, 1]; an empty sample has no quantile (throws).
double quantile_type7(std::vector<double> values, double p);
Summary summarise(const std::vector<double>& values);

}  // namespace vpf::report
