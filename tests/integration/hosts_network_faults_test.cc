// Network faults between emulated hosts (tests/integration/emulated_hosts.h): 5 % random
// loss of every packet a host receives (nftables) and a 10 s partition (its link down, then
// up). RELIABLE topics lose nothing once the network heals, and PPO under loss pairs every
// observation with its own step's result: each episode the trainer logs has the steps,
// the mean distance and the return that the env itself reported for it.
// Root (skipped elsewhere). DDS domains: 196 (loss and partition), 197 (PPO under loss),
// 198 (its SL start).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include "tests/integration/emulated_hosts.h"
#include "tests/integration/recording_test_support.h"
#include "tests/integration/short_ppo_setup.h"

namespace vpf::testing {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

constexpr size_t kTestPathSteps = 145;

std::pair<long, long> monitor_count(const std::string& json, const std::string& topic) {
  const std::regex pattern("\"" + topic + "\":\\{\"count\":([0-9]+),\"lost\":([0-9]+)");
  std::smatch match;
  if (!std::regex_search(json, match, pattern)) return {-1, -1};
  return {std::stol(match[1]), std::stol(match[2])};
}

TEST(NetworkFaults, LossAndAPartitionLoseNoReliableSample) {
  if (const std::string why = EmulatedHosts::unavailable_reason(); !why.empty()) GTEST_SKIP() << why;
  EmulatedHosts hosts(3);
  hosts.drop_received_percent(1, 5);  // the monitor's host loses 5 % of what it receives
  const std::string file = temp_file("faults.mcap");
  auto recorder = hosts.start(2, "vpf-record", {"-o", file, "--domain", "196", "--quiet"});
  auto monitor =
      hosts.start(1, "vpf-monitor", {"--json", "--reliable", "--episodes", "1", "--duration", "90", "--domain", "196"});
  // 10 steps a second: the episode lasts 14.5 s, and the recorder's host is cut off for 10 s of it.
  auto sim = hosts.start(
      0, "vpf-sim", {"--path", "test", "--rate-hz", "10", "--wait-subscribers", "2", "--domain", "196", "--quiet"});
  std::this_thread::sleep_for(seconds(4));  // discovery (~1-2 s), then the episode runs
  hosts.set_link_up(2, false);
  std::this_thread::sleep_for(seconds(10));
  hosts.set_link_up(2, true);
  ASSERT_EQ(sim->wait(seconds(60)), 0) << sim->stderr_text();
  ASSERT_EQ(monitor->wait(seconds(60)), 0) << monitor->stderr_text();
  std::this_thread::sleep_for(seconds(1));  // the recorder's last flush
  recorder->signal(SIGINT);
  ASSERT_EQ(recorder->wait(seconds(30)), 0) << recorder->stderr_text();

  EXPECT_GT(hosts.dropped_received(1), 10u) << "the loss rule dropped nothing";
  const std::string json = monitor->stdout_text();
  EXPECT_EQ(monitor_count(json, "vpf/observation"), std::make_pair(long(kTestPathSteps), 0L)) << json;
  EXPECT_EQ(monitor_count(json, "vpf/step_result"), std::make_pair(long(kTestPathSteps), 0L)) << json;
  std::vector<uint64_t> sequences;
  for (const auto& s : read_recording(file))
    if (s.topic == "vpf/observation") sequences.push_back(s.sequence);
  ASSERT_EQ(sequences.size(), kTestPathSteps) << "the partitioned recorder";
  for (size_t i = 1; i < sequences.size(); ++i) EXPECT_EQ(sequences[i], sequences[i - 1] + 1) << "at " << i;
  fs::remove(file);
}

// What an env said of each episode it ended: "vpf sim [env K]: episode E ended (REASON) after
// N steps: mean distance D mm, reward R (...)", by episode.
struct EnvEpisode {
  int steps;
  double mean_distance_mm, reward;
};
std::map<int, EnvEpisode> episodes_in_env_log(const fs::path& log) {
  std::ifstream in(log);
  const std::regex line(
      R"(episode ([0-9]+) ended \([a-z_]+\) after ([0-9]+) steps: mean distance ([-0-9.]+) mm, reward ([-0-9.]+))");
  std::map<int, EnvEpisode> episodes;
  for (std::string text; std::getline(in, text);) {
    std::smatch m;
    if (std::regex_search(text, m, line))
      episodes[std::stoi(m[1])] = {std::stoi(m[2]), std::stod(m[3]), std::stod(m[4])};
  }
  return episodes;
}

// The short PPO runs' SL start, trained in ctest's step before the cases (short_ppo_setup.h).
TEST(SuiteCheckpoint, IsTrained) { EXPECT_FALSE(short_sl_start("198").empty()) << "training the checkpoint failed"; }

TEST(NetworkFaults, PpoUnderPacketLossPairsEveryObservationWithItsOwnResult) {
  if (const std::string why = EmulatedHosts::unavailable_reason(); !why.empty()) GTEST_SKIP() << why;
  if (!fs::exists(fs::path(VPF_BIN_DIR) / "vpf-train")) GTEST_SKIP() << "built without the trainer (no libtorch)";
  const fs::path dir = fs::temp_directory_path() / ("vpf_faults_it_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = write_short_path(dir);
  const std::string checkpoint = short_sl_start("198");
  ASSERT_FALSE(checkpoint.empty());
  EmulatedHosts hosts(2);
  hosts.drop_received_percent(0, 5);  // both ways: the envs' host and the trainer's
  hosts.drop_received_percent(1, 5);
  auto farm = hosts.start(0, "vpf-farm",
                          {"--envs", "2", "--log-dir", (dir / "farm").string(), "--path", path, "--max-steps", "20",
                           "--off-track", "0.3", "--domain", "197"});
  const fs::path out = dir / "ppo";
  auto trainer = hosts.start(1, "vpf-train",
                             {"ppo",        "--init",          checkpoint, "--env-ids",        "0,1", "--epochs",
                              "16",         "--buffer-size",   "64",       "--minibatch-size", "32",  "--update-epochs",
                              "1",          "--critic-epochs", "1",        "--path",           path,  "--max-steps",
                              "20",         "--threads",       "2",        "--domain",         "197", "--out",
                              out.string(), "--close-envs"});
  ASSERT_EQ(trainer->wait(seconds(180)), 0) << trainer->stderr_text();
  ASSERT_EQ(farm->wait(seconds(30)), 0) << farm->stderr_text();
  EXPECT_GT(hosts.dropped_received(0) + hosts.dropped_received(1), 10u) << "the loss rules dropped nothing";

  // ppo_episodes.csv: ppo_episode,env_id,env_episode,return,steps,mean_distance_m,end_reason,env_return
  const std::map<int, EnvEpisode> env_said[2] = {episodes_in_env_log(dir / "farm" / "env0.log"),
                                                 episodes_in_env_log(dir / "farm" / "env1.log")};
  std::ifstream csv(out / "ppo_episodes.csv");
  std::string row;
  std::getline(csv, row);
  int rows = 0;
  while (std::getline(csv, row)) {
    std::vector<std::string> f;
    std::stringstream fields(row);
    for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 8u) << row;
    const int env = std::stoi(f[1]), episode = std::stoi(f[2]);
    ASSERT_TRUE(env == 0 || env == 1) << row;
    const auto it = env_said[env].find(episode);
    ASSERT_NE(it, env_said[env].end()) << "env " << env << " never ended episode " << episode << ": " << row;
    EXPECT_EQ(std::stoi(f[4]), it->second.steps) << row;
    EXPECT_NEAR(std::stod(f[5]) * 1e3, it->second.mean_distance_mm, 0.006) << row;
    EXPECT_NEAR(std::stod(f[7]), it->second.reward, 0.51) << row;
    ++rows;
  }
  EXPECT_EQ(rows, 16);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vpf::testing
