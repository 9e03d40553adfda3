#pragma once
// Welch's two-sample t-test (unequal variances), two-sided: a second opinion beside
// Mann-Whitney for the Table IV comparison (a test of the means, assuming roughly normal
// samples).
//   t = (mean_a - mean_b) / sqrt(s_a²/n_a + s_b²/n_b)
//   df = (s_a²/n_a + s_b²/n_b)² / ((s_a²/n_a)²/(n_a - 1) + (s_b²/n_b)²/(n_b - 1))
//   p = P(|T_df| >= |t|)   (Welch-Satterthwaite df, not rounded)

#include <vector>

namespace vpf::report {

struct WelchResult {
  double t = 0;
  double df = 0;
  double p_value = 1;          // two-sided
  double mean_difference = 0;  // mean_a - mean_b
};

// Throws std::invalid_argument when a sample has fewer than 2 values or a non-finite
// value. Both samples constant: p is 1 for equal means and 0 for different ones (the
// limit of the test; there is no spread to judge against), df = NaN.
WelchResult welch_t_test(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace vpf::report
