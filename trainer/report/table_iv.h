#pragma once
// Two evaluations side by side in the layout of paper Table IV: for each policy an error
// (mm) and a duration (s) column; rows mean ± SD, min–max, median, IQR and the p-value of
// the difference (two-sided Mann-Whitney U: the same p appears under both policies, as
// in the paper). Below: completion and axis energy, and a note with Welch's t-test.

#include <string>

#include "trainer/report/eval_result.h"

namespace vpf::report {

struct NamedResult {
  std::string name;  // as the columns are headed: "SL-500", "hybrid"
  EvalResult result;
};

struct ComparisonP {  // p-values of a vs b; NaN where a sample is too small
  double error_mann_whitney, duration_mann_whitney, energy_mann_whitney;
  double error_welch, duration_welch, energy_welch;
  bool error_exact = false, duration_exact = false;  // Mann-Whitney used the exact distribution
};
ComparisonP compare_p_values(const EvalResult& a, const EvalResult& b);

// The table as text, lines ending in '\n'. Widths count characters, not bytes (±, –).
std::string format_table_iv(const NamedResult& a, const NamedResult& b);

// "0.0312", "1.08e-05", "n/a" for NaN.
std::string format_p(double p);

}  // namespace vpf::report
