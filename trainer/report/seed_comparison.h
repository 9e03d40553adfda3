#pragma once
// Hybrid against SL across training seeds [ours]: the comparison that counts independent
// outcomes only. Each eval file is one trained policy (one seed) evaluated N times; its N
// runs are not independent of one another (same weights; in the ideal cell without noise
// the +x runs are even copies), so a seed contributes ONE outcome: the mean of its runs'
// mean errors (and its completion rate, and the mean duration of its completed runs).
// Per arm: the seeds' mean, SD and 95 % confidence interval of the mean (Student's t,
// n - 1 df); against the baseline arm: Welch's t-test and Mann-Whitney U on the per-seed
// errors; and, when both arms list the same number of files, a paired t-test on the per-seed
// differences [ours]: the i-th file of every arm must then be the same training seed (the demo
// writes them so), which shares that seed's data and, for the hybrid, its SL start, so the
// seed-to-seed spread largely cancels. The table says how many distinct run outcomes each
// arm's files held.
//
// `vpf eval --seeds [--baseline ARM] [--markdown OUT.md] [--json OUT.json]
//  'ARM=A.json,B.json,...' ...` prints it (Markdown) and writes the files. Exit status
// 0 ok, 1 a file missing or malformed (named), 2 bad usage (the entry named).

#include <iosfwd>
#include <string>
#include <vector>

#include "pipeline/json.h"
#include "trainer/report/eval_result.h"
#include "trainer/report/summary_stats.h"

namespace vpf::report {

struct SeedArm {
  std::string name;
  std::vector<std::string> files;   // one per training seed
  std::vector<EvalResult> results;  // read from them
};

struct ArmStats {
  std::string name;
  std::vector<double> seed_error_mm, seed_completion, seed_duration_s;  // one per seed
  Summary error_mm, completion;
  double error_ci95_mm = 0;  // half-width of the 95 % CI of the mean (NaN for n < 2)
  double completion_ci95 = 0;
  double duration_mean_s = 0;               // over seeds with a completed run (NaN if none)
  std::size_t runs = 0, distinct_runs = 0;  // runs in the files, and how many differ
  bool baseline = false;
  double welch_p = 1, mann_whitney_p = 1;  // per-seed errors against the baseline arm
  double paired_p = 1;                     // paired t on per-seed differences (NaN: not paired)
  double paired_mean_diff_mm = 0;          // mean of (this arm - baseline) per seed
};

// t such that P(T <= t) = p for Student's t with df degrees of freedom (bisection on the
// CDF, as precise as the CDF: |error| < 1e-6). Throws std::invalid_argument unless
// 0 < p < 1 and df > 0.
double student_t_quantile(double p, double df);

// Two-sided paired t-test of a against b (equal sizes >= 2): p of the mean difference; 0 or 1
// when every difference is the same (nonzero or zero). NaN for other sizes.
double paired_t_p(const std::vector<double>& a, const std::vector<double>& b);

// The statistics of every arm; baseline: an arm's name, empty = the first arm.
// Throws std::invalid_argument for an unknown baseline or an arm without files.
std::vector<ArmStats> compare_seeds(const std::vector<SeedArm>& arms, const std::string& baseline);

std::string format_seed_table_markdown(const std::vector<ArmStats>& stats);
Json seed_table_json(const std::vector<ArmStats>& stats, const std::vector<SeedArm>& arms);

int run_seeds(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace vpf::report
