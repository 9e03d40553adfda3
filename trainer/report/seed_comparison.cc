#include "trainer/report/seed_comparison.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "trainer/report/eval_json.h"
#include "trainer/report/mann_whitney.h"
#include "trainer/report/report_cli.h"
#include "trainer/report/special_functions.h"
#include "trainer/report/welch_t_test.h"

namespace vpf::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kUsage =
    "usage: vpf eval seeds [--baseline ARM] [--markdown OUT.md] [--json OUT.json] 'ARM=A.json,B.json,...' ...";

double mean_of(const std::vector<double>& v) {
  if (v.empty()) return kNaN;
  double sum = 0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double ci95_half_width(const Summary& s) {
  if (s.n < 2) return kNaN;
  return student_t_quantile(0.975, static_cast<double>(s.n - 1)) * s.sd / std::sqrt(static_cast<double>(s.n));
}

// How many runs differ: two runs with the same direction, error and duration are copies.
std::size_t distinct_runs(const std::vector<EvalResult>& results) {
  std::set<std::string> seen;
  for (const EvalResult& r : results)
    for (const EvalRun& run : r.runs) {
      char key[128];
      std::snprintf(key, sizeof key, "%s|%.9g|%.9g|%d", r.policy.c_str(), run.mean_error_mm, run.duration_s,
                    run.completed ? 1 : 0);
      seen.insert(key);
    }
  return seen.size();
}

ArmStats stats_of(const SeedArm& arm) {
  if (arm.results.empty()) throw std::invalid_argument("arm '" + arm.name + "' has no eval files");
  ArmStats s;
  s.name = arm.name;
  for (const EvalResult& r : arm.results) {
    const EvalSummary summary = summarise(r);
    s.seed_error_mm.push_back(summary.error_mm.mean);
    s.seed_completion.push_back(summary.completion_rate);
    if (summary.duration_s.n > 0) s.seed_duration_s.push_back(summary.duration_s.mean);
    s.runs += r.runs.size();
  }
  s.error_mm = summarise(s.seed_error_mm);
  s.completion = summarise(s.seed_completion);
  s.error_ci95_mm = ci95_half_width(s.error_mm);
  s.completion_ci95 = ci95_half_width(s.completion);
  s.duration_mean_s = mean_of(s.seed_duration_s);
  s.distinct_runs = distinct_runs(arm.results);
  return s;
}

std::string number(double v, const char* format = "%.2f") {
  if (!std::isfinite(v)) return "–";
  char text[32];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

std::string p_text(double p) {
  if (!std::isfinite(p)) return "–";
  char text[32];
  std::snprintf(text, sizeof text, p < 0.001 ? "%.1e" : "%.3f", p);
  return text;
}

Json numbers(const std::vector<double>& v) { return Json(v); }

// A figure that compares an arm with the baseline: none (null) for the baseline itself.
Json against_baseline(const ArmStats& arm, double value) { return arm.baseline ? Json(nullptr) : Json(value); }

// "ARM=A.json,B.json" -> arm name and files; false when malformed.
bool split_arm(const std::string& entry, SeedArm& arm) {
  const std::size_t eq = entry.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 >= entry.size()) return false;
  arm.name = entry.substr(0, eq);
  std::stringstream files(entry.substr(eq + 1));
  for (std::string f; std::getline(files, f, ',');) {
    if (f.empty()) return false;
    arm.files.push_back(f);
  }
  return !arm.files.empty();
}

}  // namespace

double student_t_quantile(double p, double df) {
  if (!(p > 0 && p < 1) || !(df > 0)) throw std::invalid_argument("student_t_quantile: need 0 < p < 1 and df > 0");
  double lo = -1e3, hi = 1e3;
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, df) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double paired_t_p(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.size() < 2) return kNaN;
  std::vector<double> diff;
  for (std::size_t i = 0; i < a.size(); ++i) diff.push_back(a[i] - b[i]);
  const Summary d = summarise(diff);
  if (d.sd == 0) return d.mean == 0 ? 1.0 : 0.0;
  const double n = static_cast<double>(d.n);
  return student_t_two_sided_p(d.mean / (d.sd / std::sqrt(n)), n - 1);
}

std::vector<ArmStats> compare_seeds(const std::vector<SeedArm>& arms, const std::string& baseline) {
  std::vector<ArmStats> out;
  for (const SeedArm& arm : arms) out.push_back(stats_of(arm));
  std::size_t base = 0;
  if (!baseline.empty()) {
    base = out.size();
    for (std::size_t i = 0; i < out.size(); ++i)
      if (out[i].name == baseline) base = i;
    if (base == out.size()) throw std::invalid_argument("--baseline '" + baseline + "' names no arm");
  }
  out[base].baseline = true;
  for (ArmStats& s : out) {
    if (s.baseline) {
      s.welch_p = s.mann_whitney_p = s.paired_p = s.paired_mean_diff_mm = kNaN;
      continue;
    }
    s.paired_p = paired_t_p(s.seed_error_mm, out[base].seed_error_mm);
    s.paired_mean_diff_mm = std::isfinite(s.paired_p) ? s.error_mm.mean - out[base].error_mm.mean : kNaN;
    const bool testable = s.seed_error_mm.size() >= 2 && out[base].seed_error_mm.size() >= 2;
    s.welch_p = testable ? welch_t_test(s.seed_error_mm, out[base].seed_error_mm).p_value : kNaN;
    s.mann_whitney_p = mann_whitney_u(s.seed_error_mm, out[base].seed_error_mm).p_value;
  }
  return out;
}

std::string format_seed_table_markdown(const std::vector<ArmStats>& stats) {
  std::ostringstream out;
  out << "| arm | seeds | error (mm), mean ± 95 % CI | SD | min–max | completed, mean ± 95 % CI | duration (s) | "
         "distinct runs | p Welch | p Mann–Whitney | paired: mean diff (mm), p |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ArmStats& s : stats) {
    out << "| " << s.name << (s.baseline ? " (baseline)" : "") << " | " << s.error_mm.n << " | "
        << number(s.error_mm.mean) << " ± " << number(s.error_ci95_mm) << " | " << number(s.error_mm.sd) << " | "
        << number(s.error_mm.min) << "–" << number(s.error_mm.max) << " | " << number(100 * s.completion.mean, "%.0f")
        << " % ± " << number(100 * s.completion_ci95, "%.0f") << " | " << number(s.duration_mean_s) << " | "
        << s.distinct_runs << " of " << s.runs << " | " << (s.baseline ? "–" : p_text(s.welch_p)) << " | "
        << (s.baseline ? "–" : p_text(s.mann_whitney_p)) << " | "
        << (s.baseline || !std::isfinite(s.paired_p)
                ? std::string("–")
                : number(s.paired_mean_diff_mm, "%+.2f") + ", " + p_text(s.paired_p))
        << " |\n";
  }
  out << "\nOne outcome per training seed (the mean of its runs' mean errors): runs of one policy are not "
         "independent. CI: Student's t, n − 1 df. Tests: per-seed errors against the baseline, two-sided; "
         "paired: t-test on the per-seed differences, the i-th file of each arm being the same training seed.\n";
  return out.str();
}

Json seed_table_json(const std::vector<ArmStats>& stats, const std::vector<SeedArm>& arms) {
  Json out = Json::array();
  for (std::size_t i = 0; i < stats.size(); ++i) {
    const ArmStats& s = stats[i];
    out.push_back(Json{{"arm", s.name},
                       {"baseline", s.baseline},
                       {"files", arms[i].files},
                       {"seed_error_mm", numbers(s.seed_error_mm)},
                       {"seed_completion", numbers(s.seed_completion)},
                       {"error_mean_mm", s.error_mm.mean},
                       {"error_sd_mm", s.error_mm.sd},
                       {"error_ci95_mm", s.error_ci95_mm},
                       {"completion_mean", s.completion.mean},
                       {"completion_ci95", s.completion_ci95},
                       {"duration_mean_s", s.duration_mean_s},
                       {"runs", s.runs},
                       {"distinct_runs", s.distinct_runs},
                       {"welch_p", against_baseline(s, s.welch_p)},
                       {"mann_whitney_p", against_baseline(s, s.mann_whitney_p)},
                       {"paired_t_p", against_baseline(s, s.paired_p)},
                       {"paired_mean_diff_mm", against_baseline(s, s.paired_mean_diff_mm)}});
  }
  return Json{{"comparison", "across training seeds"}, {"arms", std::move(out)}};
}

int run_seeds(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CliArgs cli("vpf eval seeds", "Arms compared across training seeds: one outcome per seed, CI and tests.");
  cli.add_option("baseline", "ARM", "the arm the others are tested against (default: the first)");
  cli.add_option("markdown", "OUT.md", "also write the table here");
  cli.add_option("json", "OUT.json", "also write the figures here");
  cli.allow_positionals("'ARM=A.json,B.json,...' ...", 1, 1000);
  if (const auto exit_code = parse_subcommand(cli, args, err)) return *exit_code;
  const std::string baseline = cli.get("baseline"), markdown_file = cli.get("markdown"), json_file = cli.get("json");
  std::vector<SeedArm> arms;
  for (const std::string& entry : cli.positionals()) {
    SeedArm arm;
    if (!split_arm(entry, arm)) {
      err << "vpf eval seeds: '" << entry << "' is not ARM=FILE.json,FILE.json,...\n" << kUsage << "\n";
      return 2;
    }
    for (const SeedArm& seen : arms)
      if (seen.name == arm.name) {
        err << "vpf eval seeds: arm '" << arm.name << "' given twice\n";
        return 2;
      }
    try {
      for (const std::string& f : arm.files) arm.results.push_back(read_eval_json(f));
    } catch (const JsonError& e) {
      err << "vpf eval seeds: " << e.what() << "\n";
      return 1;
    }
    arms.push_back(std::move(arm));
  }
  if (arms.empty()) {
    err << "vpf eval seeds: no arms\n" << kUsage << "\n";
    return 2;
  }
  std::vector<ArmStats> stats;
  try {
    stats = compare_seeds(arms, baseline);
  } catch (const std::invalid_argument& e) {
    err << "vpf eval seeds: " << e.what() << "\n";
    return 2;
  }
  const std::string table = format_seed_table_markdown(stats);
  out << table;
  const auto write = [&](const std::string& file, const std::string& text) {
    std::ofstream f(file);
    f << text;
    if (!f) {
      err << "vpf eval seeds: cannot write '" << file << "'\n";
      return false;
    }
    return true;
  };
  if (!markdown_file.empty() && !write(markdown_file, table)) return 1;
  if (!json_file.empty() && !write(json_file, dump_json(seed_table_json(stats, arms), 2, json_file) + "\n")) return 1;
  return 0;
}

}  // namespace vpf::report
