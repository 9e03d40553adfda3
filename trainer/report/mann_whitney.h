#pragma once
// Two-sided Mann-Whitney U test (Wilcoxon rank-sum) of two independent samples: does one
// tend to give larger values than the other? No normality assumed, which suits 10 runs
// per policy (paper Table IV reports p < 0.05 for 10 vs 10 without naming its test).
//
// Method, as R's wilcox.test(a, b) with its defaults:
//  - exact: both samples at most kExactMaxSize values and no ties — the exact null
//    distribution of U (every split of the pooled ranks equally likely),
//    p = min(1, 2 P(U <= min(U_a, U_b)));
//  - otherwise the normal approximation with mid-ranks for ties, the tie-corrected variance
//      var U = n_a n_b / 12 ((n + 1) - sum(t³ - t) / (n (n - 1)))
//    and a continuity correction of 0.5 toward the mean.

#include <string>
#include <vector>

namespace vpf::report {

struct MannWhitneyResult {
  double u_a = 0;              // U of sample a: pairs (a_i, b_j) with a_i > b_j, ties counted 1/2
  double u_b = 0;              // n_a n_b - u_a
  double p_value = 1;          // two-sided
  bool exact = false;          // exact distribution (true) or normal approximation
  double z = 0;                // the approximation's statistic (0 when exact)
  std::string method() const;  // e.g. "Mann-Whitney U, exact"
};

constexpr std::size_t kMannWhitneyExactMaxSize = 49;  // R: exact when n < 50

// Throws std::invalid_argument for an empty sample or a non-finite value. All values
// equal (no spread at all): p = 1.
MannWhitneyResult mann_whitney_u(const std::vector<double>& a, const std::vector<double>& b);

// P(U <= u) under the null hypothesis for samples of sizes n_a, n_b without ties
// (exposed for tests). Counts the splits with the q-binomial recurrence
// N(m, n; u) = N(m - 1, n; u - n) + N(m, n - 1; u).
double mann_whitney_exact_cdf(std::size_t n_a, std::size_t n_b, double u);

}  // namespace vpf::report
