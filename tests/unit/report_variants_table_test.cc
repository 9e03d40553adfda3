// `vpf eval --table`: many eval files in one grid, stars against a baseline row.
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "trainer/report/eval_json.h"
#include "trainer/report/variants_table.h"

namespace vpf::report {
namespace {

// n runs with errors base, base + step, ...; the last `failed` runs did not complete.
EvalResult runs(double base_mm, double step_mm, int n = 10, int failed = 0) {
  EvalResult r;
  r.path = "test";
  for (int i = 0; i < n; ++i)
    r.runs.push_back({i % 2 ? "-x" : "+x", base_mm + step_mm * i, 3.0, i < n - failed, 900,
                      static_cast<uint64_t>(i + 1), 100, i < n - failed ? "path_complete" : "off_track"});
  return r;
}

TEST(VariantsTable, GridOfMediansMeansCompletionAndStars) {
  const std::vector<TableCell> cells = {
      {"SL", "test", runs(1.0, 0.1)},  // 1.0 .. 1.9: median 1.45
      {"SL", "uturn", runs(2.0, 0.0)},
      {"Hybrid", "test", runs(0.1, 0.1)},          // 0.1 .. 1.0: separated from SL -> star
      {"Hybrid", "uturn", runs(2.0, 0.0, 10, 3)},  // same errors as SL: no star, 7/10 completed
  };
  const std::string table = format_variants_table(cells, "SL");
  EXPECT_NE(table.find("| policy | test | uturn |"), std::string::npos) << table;
  EXPECT_NE(table.find("| SL | 1.45 (1.45) 10/10 | 2.00 (2.00) 10/10 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| Hybrid | 0.55 (0.55) 10/10 * | 2.00 (2.00) 7/10 |"), std::string::npos) << table;
  EXPECT_LT(table.find("| SL |"), table.find("| Hybrid |"));  // rows keep their order
  EXPECT_THROW(format_variants_table(cells, "PPO"), std::invalid_argument);
}

TEST(VariantsTable, MissingCellsShowADash) {
  const std::string table = format_variants_table({{"A", "x", runs(1, 0)}, {"B", "y", runs(1, 0)}}, "");
  EXPECT_NE(table.find("| A | 1.00 (1.00) 10/10 | – |"), std::string::npos) << table;
  EXPECT_EQ(table.find('*'), std::string::npos);
}

TEST(VariantsTable, CommandNamesTheBadEntryOrFile) {
  const std::string file = ::testing::TempDir() + "/variants_sl.json";
  write_eval_json(runs(1, 0.1), file);
  std::ostringstream out, err;
  EXPECT_EQ(run_table({"--baseline", "SL", "SL|test=" + file}, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("| SL | 1.45"), std::string::npos);
  std::ostringstream out2, err2;
  EXPECT_EQ(run_table({"SL-test=" + file}, out2, err2), 2);
  EXPECT_NE(err2.str().find("entry 'SL-test="), std::string::npos) << err2.str();
  std::ostringstream out3, err3;
  EXPECT_EQ(run_table({"SL|test=" + file, "SL|test=" + file}, out3, err3), 2);
  EXPECT_NE(err3.str().find("given twice"), std::string::npos);
  std::ostringstream out4, err4;
  EXPECT_EQ(run_table({"SL|test=/nonexistent/x.json"}, out4, err4), 1);
  EXPECT_NE(err4.str().find("/nonexistent/x.json"), std::string::npos) << err4.str();
  std::ostringstream out5, err5;
  EXPECT_EQ(run_table({"--baseline", "PPO", "SL|test=" + file}, out5, err5), 2);
  EXPECT_NE(err5.str().find("'PPO'"), std::string::npos);
}

}  // namespace
}  // namespace vpf::report
