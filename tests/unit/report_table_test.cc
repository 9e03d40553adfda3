// The Table IV comparison and the `--compare` entry point.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "trainer/report/compare_command.h"
#include "trainer/report/eval_json.h"
#include "trainer/report/table_iv.h"

namespace vpf::report {
namespace {

// 10 runs alternating +x / -x with the given errors and durations.
EvalResult ten_runs(double error_base_mm, double duration_base_s, double energy_j) {
  EvalResult r;
  r.path = "test";
  for (int i = 0; i < 10; ++i)
    r.runs.push_back({i % 2 ? "-x" : "+x", error_base_mm + 0.5 * i, duration_base_s + 0.03 * i, true, energy_j + i,
                      static_cast<uint64_t>(i + 1), 1000, "path_complete"});
  return r;
}

TEST(TableIV, LayoutAndValues) {
  const NamedResult sl{"SL", ten_runs(37.0, 34.7, 900)};
  const NamedResult hybrid{"hybrid", ten_runs(29.0, 31.6, 800)};
  const std::string table = format_table_iv(sl, hybrid);
  // SL errors 37.0, 37.5, ..., 41.5: mean 39.25, SD sqrt(0.25 * 82.5 / 9) = 1.51,
  // median 39.25, IQR 0.5 * 4.5 = 2.25 (type 7).
  EXPECT_NE(table.find("SL error (mm)"), std::string::npos) << table;
  EXPECT_NE(table.find("hybrid duration (s)"), std::string::npos);
  EXPECT_NE(table.find("39.25 ± 1.51"), std::string::npos) << table;
  EXPECT_NE(table.find("37.00–41.50"), std::string::npos);
  EXPECT_NE(table.find("29.00–33.50"), std::string::npos);
  EXPECT_NE(table.find("2.25"), std::string::npos);
  // Fully separated 10 vs 10: exact Mann-Whitney p = 2 / 184756 = 1.08e-05, significant.
  EXPECT_NE(table.find("1.08e-05 *"), std::string::npos) << table;
  EXPECT_NE(table.find("exact for error"), std::string::npos);
  EXPECT_NE(table.find("Welch's t-test: error p = "), std::string::npos);
  EXPECT_NE(table.find("SL: 10/10 (100 %)"), std::string::npos) << table;
  EXPECT_NE(table.find("904.5 ± 3.0"), std::string::npos) << table;  // energy 900..909
  // Rows in Table IV's order.
  const auto mean = table.find("mean ± SD"), range = table.find("min–max"), median = table.find("median"),
             iqr = table.find("IQR"), p = table.find("\np ");
  EXPECT_LT(mean, range);
  EXPECT_LT(range, median);
  EXPECT_LT(median, iqr);
  EXPECT_LT(iqr, p);
}

TEST(TableIV, SameResultIsNotSignificant) {
  const ComparisonP p = compare_p_values(ten_runs(30, 31, 800), ten_runs(30, 31, 800));
  EXPECT_GT(p.error_mann_whitney, 0.9);
  EXPECT_GT(p.duration_welch, 0.9);
}

TEST(TableIV, NoCompletedRunsGivesNoDurationStatistics) {
  EvalResult failed = ten_runs(80, 3, 50);
  for (auto& run : failed.runs) run.completed = false;
  const ComparisonP p = compare_p_values(ten_runs(30, 31, 800), failed);
  EXPECT_TRUE(std::isnan(p.duration_mann_whitney));
  EXPECT_LT(p.error_mann_whitney, 0.05);
  const std::string table = format_table_iv({"ok", ten_runs(30, 31, 800)}, {"broken", failed});
  EXPECT_NE(table.find("broken: 0/10 (0 %)"), std::string::npos) << table;
  EXPECT_NE(table.find("n/a"), std::string::npos);
}

TEST(CompareCommand, ReadsTwoFilesAndPrintsTheTable) {
  const std::string a = ::testing::TempDir() + "/sl500.json", b = ::testing::TempDir() + "/hybrid.json";
  write_eval_json(ten_runs(37.0, 34.7, 900), a);
  write_eval_json(ten_runs(29.0, 31.6, 800), b);
  std::ostringstream out, err;
  EXPECT_EQ(run_compare({a, b}, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("sl500 error (mm)"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("hybrid duration (s)"), std::string::npos);
  std::ostringstream named;
  EXPECT_EQ(run_compare({a, b, "--names", "SL-500,Hybrid"}, named, err), 0);
  EXPECT_NE(named.str().find("SL-500 error (mm)"), std::string::npos);
}

TEST(CompareCommand, BadUsageAndBadFiles) {
  std::ostringstream out, err;
  EXPECT_EQ(run_compare({"only_one.json"}, out, err), 2);
  EXPECT_NE(err.str().find("missing argument: A.json B.json"), std::string::npos);
  EXPECT_EQ(run_compare({"a.json", "b.json", "--names", "x"}, out, err), 2);
  EXPECT_EQ(run_compare({"a.json", "b.json", "--bogus"}, out, err), 2);
  const std::string good = ::testing::TempDir() + "/good.json", broken = ::testing::TempDir() + "/broken.json";
  write_eval_json(ten_runs(30, 31, 800), good);
  std::ofstream(broken) << "{\"runs\": [";
  std::ostringstream err2;
  EXPECT_EQ(run_compare({good, broken}, out, err2), 1);
  // One line naming the file and where it ends too early.
  EXPECT_EQ(err2.str().rfind("vpf eval compare: " + broken + ":1:11: ", 0), 0u) << err2.str();
  EXPECT_NE(err2.str().find("unexpected end of input"), std::string::npos) << err2.str();
  const std::string message = err2.str();
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
}

}  // namespace
}  // namespace vpf::report
