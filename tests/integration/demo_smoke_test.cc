// `vpf demo` end to end at the hidden `smoke` profile: real child processes over real DDS
// (recorder, expert sim, SL trainer, env sims + PPO trainer, two evaluations, Table IV),
// leaving the run folder's layout and report.md; Ctrl-C stops every stage cleanly.
// DDS domains: 175-179, 184.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pipeline/cpu_features.h"
#include "tests/integration/child_process.h"

namespace vpf::testing {
namespace {

namespace fs = std::filesystem;

// A demo trains: these cases have a timeout of their own (tests/integration/CMakeLists.txt),
// long enough for a slow CPU in fp32, so a slow machine makes them slow, not red.
constexpr std::chrono::seconds kDemoLimit{1100};

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("vpf_demo_it_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(DemoSmoke, EveryStageRunsAndLeavesTheRunFolder) {
  const fs::path out = temp_dir("smoke");
  const std::vector<std::string> args = {"demo", "--out", out.string(), "--profile", "smoke", "--domain", "175"};
  std::string err, stdout_text;
  ASSERT_EQ(run_to_end("vpf", args, &err, &stdout_text, kDemoLimit), 0) << err << stdout_text;

  for (const char* sub : {"recordings", "checkpoints", "metrics", "plots", "logs"})
    EXPECT_TRUE(fs::is_directory(out / sub)) << sub;
  EXPECT_GT(fs::file_size(out / "recordings/collect.mcap"), 10'000u);
  EXPECT_TRUE(fs::exists(out / "checkpoints/sl2_final.ckpt"));
  EXPECT_TRUE(fs::exists(out / "checkpoints/sl1_hybrid_start.ckpt"));
  EXPECT_TRUE(fs::exists(out / "metrics/sl_losses.csv"));
  EXPECT_TRUE(fs::exists(out / "metrics/eval_sl2.json"));
  EXPECT_GT(fs::file_size(out / "plots/fig6a_sl_loss.png"), 1000u);
  EXPECT_GT(fs::file_size(out / "plots/fig8_9_sl2_trajectory.png"), 1000u);
  EXPECT_GT(fs::file_size(out / "plots/fig8_9_sl2_power_+x.png"), 1000u);
  for (const char* log : {"record.log", "train_sl.log", "sim_expert.log", "eval_sl2.log"})
    EXPECT_TRUE(fs::exists(out / "logs" / log)) << log;
  // Progress per stage with elapsed time and an ETA.
  EXPECT_NE(stdout_text.find("stage collect"), std::string::npos) << stdout_text;
  EXPECT_NE(stdout_text.find("demo ETA"), std::string::npos) << stdout_text;

  const std::string report = read_text(out / "report.md");
  EXPECT_EQ(report.find("FAILED"), std::string::npos) << report;
  EXPECT_NE(report.find("| collect | ok |"), std::string::npos) << report;
  EXPECT_NE(report.find("| sl | ok |"), std::string::npos) << report;
  EXPECT_NE(report.find("| eval | ok |"), std::string::npos) << report;
  EXPECT_NE(report.find("vpf-train sl"), std::string::npos) << report;
  EXPECT_NE(report.find("recipe `general`"), std::string::npos) << report;  // --recipe auto, ideal cell
  EXPECT_TRUE(fs::exists(out / "checkpoints/hybrid_sl1_ppo1_final.ckpt"));
  EXPECT_TRUE(fs::exists(out / "metrics/eval_hybrid_sl1_ppo1.json"));
  EXPECT_TRUE(fs::exists(out / "metrics/table_iv.txt"));
  EXPECT_NE(report.find("| ppo | ok |"), std::string::npos) << report;
  EXPECT_NE(report.find("Table IV"), std::string::npos) << report;
  EXPECT_NE(report.find("Hybrid-1+1"), std::string::npos) << report;
  EXPECT_NE(stdout_text.find("SL-2"), std::string::npos) << stdout_text;
  fs::remove_all(out);
}

// Two training seeds in the realistic cell: every file of a seed carries its tag, and the
// arms are compared across seeds (one outcome per seed, mean ± 95 % CI).
TEST(DemoSmoke, TwoSeedsInTheRealisticCellLeaveTheAcrossSeedsTable) {
  const fs::path out = temp_dir("seeds");
  std::string err, stdout_text;
  ASSERT_EQ(run_to_end("vpf",
                       {"demo", "--out", out.string(), "--profile", "smoke", "--seeds", "2", "--realism", "kr6-rsi",
                        "--precision", "auto", "--recipe", "general", "--domain", "177"},
                       &err, &stdout_text, kDemoLimit),
            0)
      << err << stdout_text;
  for (const char* seed : {"seed1", "seed2"}) {
    const std::string tag = std::string("_") + seed;
    EXPECT_TRUE(fs::exists(out / ("checkpoints/sl2" + tag + "_final.ckpt"))) << seed;
    EXPECT_TRUE(fs::exists(out / ("checkpoints/hybrid_sl1_ppo1" + tag + "_final.ckpt"))) << seed;
    EXPECT_TRUE(fs::exists(out / ("metrics/eval_sl2" + tag + ".json"))) << seed;
    EXPECT_TRUE(fs::exists(out / ("metrics/ppo_log" + tag + ".csv"))) << seed;
    EXPECT_TRUE(fs::exists(out / ("recordings/collect" + tag + ".mcap"))) << seed;
  }
  const std::string table = read_text(out / "metrics/seeds_table.md");
  EXPECT_NE(table.find("| SL-2 (baseline) | 2 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| Hybrid-1+1 | 2 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| SL-1 (start) | 2 |"), std::string::npos) << table;  // what PPO added
  // The profile's extra cell (an unseen workbench): every policy there, with its own table.
  EXPECT_TRUE(fs::exists(out / "metrics/eval_hybrid_sl1_ppo1_seed2__smoke_unseen.json"));
  const std::string cell = read_text(out / "metrics/seeds_table__smoke_unseen.md");
  EXPECT_NE(cell.find("| Hybrid-1+1 | 2 |"), std::string::npos) << cell;
  EXPECT_TRUE(fs::exists(out / "metrics/seeds_table.json"));
  const std::string report = read_text(out / "report.md");
  EXPECT_NE(report.find("across training seeds"), std::string::npos) << report;
  EXPECT_NE(report.find("--realism kr6-rsi"), std::string::npos) << report;  // every child got it
  EXPECT_NE(report.find("--seed 2"), std::string::npos) << report;
  // auto is resolved once, before any child starts, to what this CPU computes natively.
  const std::string precision = cpu_has_native_bf16() ? "bf16" : "fp32";
  EXPECT_NE(report.find("training precision: " + precision), std::string::npos) << report;
  EXPECT_NE(report.find("recipe `general`"), std::string::npos) << report;
  EXPECT_NE(read_text(out / "logs/sim_expert_seed1.log").find("--randomise --corrective 1"), std::string::npos);
  EXPECT_NE(read_text(out / "logs/sim_env0_seed2.log").find("--randomise"), std::string::npos);
  EXPECT_NE(read_text(out / "logs/train_ppo_seed2.log").find("precision = " + precision), std::string::npos);
  fs::remove_all(out);
}

// --first-seed extends a study: seed 3 alone still carries its tag, so it joins seeds 1-2.
TEST(DemoSmoke, FirstSeedRunsThatSeedAndTagsItsFiles) {
  const fs::path out = temp_dir("first_seed");
  std::string err, stdout_text;
  ASSERT_EQ(run_to_end("vpf",
                       {"demo", "--out", out.string(), "--profile", "smoke", "--first-seed", "3", "--skip-ppo",
                        "--domain", "179"},
                       &err, &stdout_text, kDemoLimit),
            0)
      << err << stdout_text;
  EXPECT_TRUE(fs::exists(out / "checkpoints/sl2_seed3_final.ckpt"));
  EXPECT_TRUE(fs::exists(out / "metrics/eval_sl2_seed3.json"));
  EXPECT_NE(read_text(out / "logs/sim_expert_seed3.log").find("--seed 3"), std::string::npos);
  EXPECT_NE(read_text(out / "report.md").find("(seeds 3–3)"), std::string::npos);
  fs::remove_all(out);
}

TEST(DemoSmoke, CtrlCStopsTheStageAndSaysWhichAndWhere) {
  const fs::path out = temp_dir("interrupt");
  ChildProcess demo("vpf-demo", {"--out", out.string(), "--profile", "smoke", "--domain", "176", "--skip-ppo"});
  // Interrupt once the trainer is up (its log exists), i.e. mid-collection or mid-SL.
  for (int i = 0; i < 600 && !fs::exists(out / "logs/train_sl.log") && demo.running(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(demo.running()) << demo.stderr_text();
  demo.signal(SIGINT);
  EXPECT_EQ(demo.wait(std::chrono::seconds(30)), 1) << demo.stderr_text();
  const std::string err = demo.stderr_text();
  EXPECT_NE(err.find("stage "), std::string::npos) << err;
  EXPECT_NE(err.find("interrupted"), std::string::npos) << err;
  const std::string report = read_text(out / "report.md");
  EXPECT_NE(report.find("FAILED"), std::string::npos) << report;
  EXPECT_NE(report.find("| failed |"), std::string::npos) << report;
  fs::remove_all(out);
}

// Options for PPO that vpf train ppo refuses stop the demo in its preflight, before minutes
// of collection and SL, with vpf train ppo's own error line.
TEST(DemoSmoke, RefusedPpoArgsStopTheDemoInThePreflight) {
  const fs::path out = temp_dir("ppoargs");
  std::string err, stdout_text;
  EXPECT_EQ(run_to_end("vpf-demo",
                       {"--out", out.string(), "--profile", "smoke", "--domain", "178", "--ppo-args", "--noise-m -0.5"},
                       &err, &stdout_text, std::chrono::seconds(60)),
            1);
  EXPECT_NE(err.find("--noise-m"), std::string::npos) << err;
  EXPECT_EQ(stdout_text.find("stage collect"), std::string::npos) << stdout_text;
  fs::remove_all(out);
}

// A user's own task: a path file and a photo of the workbench with that path's line on it,
// given to the demo, reach every sim and evaluation of the run.
TEST(DemoSmoke, OwnPathAndWorkbenchPhotoAreWhatEveryStageRunsOn) {
  const fs::path out = temp_dir("own_task");
  fs::create_directories(out);
  const fs::path path_file = out / "my_line.csv", photo = out / "my_bench.png";
  std::ofstream csv(path_file);
  csv << "x_m,y_m\n";
  std::vector<cv::Point> line_px;
  const double scale_px_m = 1000, origin_col = 299.5, origin_row = 199.5;
  for (int i = 0; i < 25; ++i) {
    const double x = -0.15 + 0.012 * i, y = 0.02 * std::sin(10 * x);
    csv << x << "," << y << "\n";
    line_px.emplace_back(static_cast<int>(origin_col + scale_px_m * x), static_cast<int>(origin_row - scale_px_m * y));
  }
  csv.close();
  cv::Mat bench(400, 600, CV_8UC3, cv::Scalar(170, 153, 140));  // BGR of the paper's grey #8C99AA
  cv::polylines(bench, line_px, false, cv::Scalar(41, 40, 120), 8);
  ASSERT_TRUE(cv::imwrite(photo.string(), bench));

  std::string err, stdout_text;
  ASSERT_EQ(run_to_end("vpf-demo",
                       {"--out", out.string(), "--profile", "smoke", "--skip-ppo", "--domain", "184", "--path",
                        path_file.string(), "--workbench-image", photo.string(), "--workbench-scale", "1000",
                        "--workbench-origin", "299.5,199.5"},
                       &err, &stdout_text, kDemoLimit),
            0)
      << err << stdout_text;
  const std::string eval = read_text(out / "metrics/eval_sl2.json");
  EXPECT_NE(eval.find("my_line.csv"), std::string::npos) << eval.substr(0, 400);
  EXPECT_NE(eval.find("my_bench.png"), std::string::npos) << "the evaluation ran on the photo: " << eval.substr(0, 400);
  const std::string collect_log = read_text(out / "logs/sim_expert.log");
  EXPECT_NE(collect_log.find("my_bench.png"), std::string::npos) << collect_log.substr(0, 600);
  const std::string report = read_text(out / "report.md");
  EXPECT_NE(report.find("my_line.csv"), std::string::npos) << report;
  EXPECT_NE(report.find("--workbench-image"), std::string::npos) << report;

  // A missing path file is one usage error before any child starts.
  EXPECT_EQ(run_to_end("vpf-demo", {"--out", out.string(), "--path", "no_such.csv", "--domain", "184"}, &err), 2);
  EXPECT_NE(err.find("no_such.csv"), std::string::npos) << err;
  fs::remove_all(out);
}

TEST(DemoSmoke, BadProfileIsAUsageError) {
  std::string err;
  EXPECT_EQ(run_to_end("vpf-demo", {"--profile", "huge", "--out", temp_dir("usage").string()}, &err), 2);
  EXPECT_NE(err.find("--profile"), std::string::npos) << err;
}

}  // namespace
}  // namespace vpf::testing
