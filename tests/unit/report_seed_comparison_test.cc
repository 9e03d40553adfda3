// Arms of training seeds compared on independent outcomes (one per seed): the t quantile,
// the per-arm CI, the tests across seeds, the copies count and the `--seeds` entry point.
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "trainer/report/eval_json.h"
#include "trainer/report/seed_comparison.h"

namespace vpf::report {
namespace {

// One policy's eval: `copies` identical runs at error_mm (what a noise-free cell gives).
EvalResult seed_result(const std::string& policy, double error_mm, int copies, bool completed = true) {
  EvalResult r;
  r.policy = policy;
  r.path = "test";
  for (int i = 0; i < copies; ++i) r.runs.push_back({"+x", error_mm, 3.1, completed, 900, 1, 145, "path_complete"});
  return r;
}

SeedArm arm(const std::string& name, std::vector<double> errors_mm) {
  SeedArm a;
  a.name = name;
  for (size_t i = 0; i < errors_mm.size(); ++i) {
    a.files.push_back(name + std::to_string(i) + ".json");
    a.results.push_back(seed_result(a.files.back(), errors_mm[i], 4));
  }
  return a;
}

TEST(SeedComparison, StudentQuantileMatchesTables) {
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.7062, 1e-4);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.30265, 1e-5);
  EXPECT_NEAR(student_t_quantile(0.975, 4), 2.77645, 1e-5);
  EXPECT_NEAR(student_t_quantile(0.5, 7), 0.0, 1e-6);
  EXPECT_THROW(student_t_quantile(1.0, 3), std::invalid_argument);
}

TEST(SeedComparison, OneOutcomePerSeedWithCiAndTests) {
  const std::vector<SeedArm> arms = {arm("SL", {4, 5, 6}), arm("hybrid", {1, 3, 2})};
  const std::vector<ArmStats> s = compare_seeds(arms, "SL");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_TRUE(s[0].baseline);
  EXPECT_EQ(s[1].error_mm.n, 3u);  // 3 seeds, not 12 runs
  EXPECT_DOUBLE_EQ(s[1].error_mm.mean, 2.0);
  EXPECT_DOUBLE_EQ(s[1].error_mm.sd, 1.0);
  EXPECT_NEAR(s[1].error_ci95_mm, 4.30265 / std::sqrt(3.0), 1e-5);  // t(0.975, 2) sd / sqrt(n)
  // Welch: t = -3 / sqrt(1/3 + 1/3) = -3.674, df = 4: p = 0.0213. Mann-Whitney, exact, 3 vs 3
  // fully separated: 2 / C(6, 3) = 0.1.
  EXPECT_NEAR(s[1].welch_p, 0.02131, 1e-4);
  EXPECT_NEAR(s[1].mann_whitney_p, 0.1, 1e-12);
  // Paired by seed: differences -3, -2, -4, mean -3, sd 1, t = -3 sqrt(3) = -5.196, df 2;
  // for df 2 the two-sided p is 1 - |t| / sqrt(2 + t^2) = 1 - 5.196 / sqrt(29) = 0.03510.
  EXPECT_NEAR(s[1].paired_p, 0.035099, 1e-5);
  EXPECT_DOUBLE_EQ(s[1].paired_mean_diff_mm, -3.0);
  EXPECT_TRUE(std::isnan(s[0].paired_p));
  EXPECT_DOUBLE_EQ(paired_t_p({1, 2}, {0, 1}), 0.0);  // every difference +1
  EXPECT_DOUBLE_EQ(paired_t_p({1, 2}, {1, 2}), 1.0);
  EXPECT_TRUE(std::isnan(paired_t_p({1, 2, 3}, {1, 2})));
  EXPECT_EQ(s[1].runs, 12u);
  EXPECT_EQ(s[1].distinct_runs, 3u);  // the 4 runs of each seed are copies
  EXPECT_DOUBLE_EQ(s[1].completion.mean, 1.0);
  const std::string md = format_seed_table_markdown(s);
  EXPECT_NE(md.find("| hybrid | 3 | 2.00 ± 2.48 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| -3.00, 0.035 |"), std::string::npos) << md;
  EXPECT_NE(md.find("SL (baseline)"), std::string::npos) << md;
  EXPECT_NE(md.find("One outcome per training seed"), std::string::npos) << md;
  ::testing::internal::CaptureStderr();
  const Json json = parse_json(dump_json(seed_table_json(s, arms), 2, "t.json"), "t.json");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << "a baseline's tests are null, not NaN";
  EXPECT_EQ(json["arms"][1]["distinct_runs"], 3) << json;
  EXPECT_NEAR(json["arms"][1]["paired_t_p"].get<double>(), 0.035099, 1e-5);
  EXPECT_TRUE(json["arms"][0]["paired_t_p"].is_null()) << json;
  EXPECT_THROW(compare_seeds(arms, "PPO"), std::invalid_argument);
}

TEST(SeedComparison, EntryPointReadsFilesAndRefusesBadInput) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("vpf_seeds_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const auto file = [&](const std::string& name, double error_mm) {
    const std::string f = (dir / name).string();
    write_eval_json(seed_result(name, error_mm, 2), f);
    return f;
  };
  const std::string a = "SL=" + file("a1", 4) + "," + file("a2", 5);
  const std::string b = "hybrid=" + file("b1", 2) + "," + file("b2", 3);
  const std::string md = (dir / "t.md").string(), js = (dir / "t.json").string();
  std::ostringstream out, err;
  EXPECT_EQ(run_seeds({a, b, "--markdown", md, "--json", js}, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("| hybrid | 2 | 2.50"), std::string::npos) << out.str();
  EXPECT_TRUE(std::filesystem::exists(md));
  EXPECT_TRUE(std::filesystem::exists(js));
  EXPECT_EQ(run_seeds({"SL="}, out, err), 2);
  EXPECT_EQ(run_seeds({a, a}, out, err), 2);  // an arm twice
  EXPECT_EQ(run_seeds({a, "--baseline"}, out, err), 2);
  std::ostringstream missing;
  EXPECT_EQ(run_seeds({"SL=" + (dir / "nope.json").string()}, out, missing), 1);
  EXPECT_NE(missing.str().find("nope.json"), std::string::npos) << missing.str();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vpf::report
