// `vpf train sl` learns from a live `vpf sim --mode expert` over real DDS (two
// processes): it collects every expert pair of the requested episodes, trains, and
// leaves a loss CSV and checkpoints. Bad checkpoints and usage errors fail clearly.
// DDS domains: 140, 141.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/integration/child_process.h"

namespace vpf::testing {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("vpf_train_it_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A short gentle S-curve, 1.5 cm between waypoints: 30 waypoints -> 29 expert steps.
std::string write_short_path(const fs::path& dir) {
  const fs::path file = dir / "short.csv";
  std::ofstream out(file);
  out << "x_m,y_m\n";
  for (int i = 0; i < 30; ++i) {
    const double x = -0.2 + 0.015 * i;
    out << x << "," << 0.03 * std::sin(8.0 * x) << "\n";
  }
  return file.string();
}

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string head_bytes(const fs::path& file, size_t n) {
  std::ifstream in(file, std::ios::binary);
  std::string bytes(n, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(n));
  return bytes.substr(0, static_cast<size_t>(in.gcount()));
}

TEST(TrainSlDds, LiveExpertEpisodesTrainAndCheckpoint) {
  const fs::path dir = temp_dir("live");
  const std::string path = write_short_path(dir);
  const fs::path out = dir / "run";
  // Through the umbrella, as a user types it. The trainer subscribes first; the sim
  // waits for its observation reader (expert mode default) before publishing.
  ChildProcess trainer("vpf", {"train", "sl", "--domain", "140", "--episodes", "2", "--epochs", "2", "--checkpoint-at",
                               "1", "--threads", "2", "--out", out.string(), "--wait-timeout", "60"});
  ChildProcess sim("vpf-sim", {"--mode", "expert", "--path", path, "--episodes", "2", "--direction", "both", "--domain",
                               "140", "--quiet"});
  ASSERT_EQ(sim.wait(std::chrono::seconds(60)), 0) << sim.stderr_text();
  ASSERT_EQ(trainer.wait(std::chrono::seconds(90)), 0) << trainer.stderr_text();

  const std::string err = trainer.stderr_text();
  EXPECT_NE(err.find("collected 58 pairs (camera-frame actions) from 2 complete episode(s)"), std::string::npos) << err;
  EXPECT_NE(err.find("epoch 2/2"), std::string::npos) << err;
  EXPECT_NE(err.find("ETA"), std::string::npos) << err;
  EXPECT_NE(trainer.stdout_text().find("vpf train sl summary: 58 pairs"), std::string::npos) << trainer.stdout_text();

  const std::vector<std::string> csv = lines_of(out / "sl_losses.csv");
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0], "epoch,learning_rate,train_loss,test_loss,train_mae_m,test_mae_m,epoch_s");
  EXPECT_EQ(csv[1].rfind("0,0.0001,", 0), 0u) << csv[1];
  EXPECT_EQ(csv[2].rfind("1,0.0001,", 0), 0u) << csv[2];
  for (const char* name : {"actor_sl_epoch0001.ckpt", "actor_sl_epoch0002.ckpt"}) {
    ASSERT_TRUE(fs::exists(out / name)) << name;
    EXPECT_EQ(head_bytes(out / name, 8), "VPFCKPT\n") << name;
    EXPECT_GT(fs::file_size(out / name), 5'000'000u) << "actor weights + Adam moments";
  }
  fs::remove_all(dir);
}

TEST(TrainSlDds, BadCheckpointFailsBeforeCollectingAndNamesTheFile) {
  const fs::path dir = temp_dir("bad");
  const fs::path file = dir / "broken.ckpt";
  std::ofstream(file) << "VPFCKPT\nnot really";
  std::string err;
  EXPECT_EQ(run_to_end("vpf-train", {"sl", "--domain", "141", "--resume", file.string(), "--out", (dir / "o").string()},
                       &err, nullptr, std::chrono::seconds(20)),
            1);
  EXPECT_NE(err.find(file.string()), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  fs::remove_all(dir);
}

TEST(TrainSlDds, UsageErrorsExitTwo) {
  std::string err;
  EXPECT_EQ(run_to_end("vpf-train", {"sl", "--epochs", "0", "--domain", "141"}, &err), 2);
  EXPECT_NE(err.find("--epochs"), std::string::npos) << err;
  EXPECT_EQ(run_to_end("vpf-train", {"dance"}, &err), 2);
  EXPECT_NE(err.find("dance"), std::string::npos) << err;
}

TEST(TrainSlDds, DescribePrintsBothNetworksWithTotals) {
  std::string out;
  ASSERT_EQ(run_to_end("vpf-train", {"--describe"}, nullptr, &out), 0);
  EXPECT_NE(out.find("total parameters: 1406882"), std::string::npos) << out;  // Table I
  EXPECT_NE(out.find("total parameters: 167105"), std::string::npos) << out;   // Table III
  EXPECT_NE(out.find("32 x 8 x 8"), std::string::npos) << out;                 // before the 2048 flatten
}

}  // namespace
}  // namespace vpf::testing
