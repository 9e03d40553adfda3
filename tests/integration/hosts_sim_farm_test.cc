// PPO over a sim farm on several hosts (emulated: tests/integration/emulated_hosts.h):
// `vpf farm` starts two envs on host 0 and one on host 1, `vpf train ppo --env-ids 0,1,2`
// on host 2 fills its buffers from all three over UDP and closes them at the end, and each
// farm then ends by itself. Also `vpf farm` on this host: a bad sim option fails once, at
// the farm, and a bad path is reported per env without a restart loop.
// An env killed mid-rollout: the trainer drops its unfinished episode, goes on with the
// others, and takes it back once `vpf farm --restart` has started it again.
// Root for the hosts (skipped elsewhere). DDS domains: 192 (hosts), 193 (SL starts), 194,
// 195 (the killed env), 199 (the killed trainer).
// A trainer killed mid-run: `--resume` from its last checkpoint, on another host, continues
// the run's episode numbering and logs exactly from there, against the same farm.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "tests/integration/emulated_hosts.h"
#include "tests/integration/short_ppo_setup.h"

namespace vpf::testing {
namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("vpf_farm_it_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::set<std::string> env_ids_in_episodes_csv(const fs::path& file) {
  std::ifstream in(file);
  std::set<std::string> ids;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string episode, env_id;
    std::getline(fields, episode, ',');
    std::getline(fields, env_id, ',');
    ids.insert(env_id);
  }
  return ids;
}

size_t lines_in(const fs::path& file) {
  std::ifstream in(file);
  size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// The short PPO runs' SL start, trained in ctest's step before the cases (short_ppo_setup.h).
TEST(SuiteCheckpoint, IsTrained) { EXPECT_FALSE(short_sl_start("193").empty()) << "training the checkpoint failed"; }

TEST(SimFarm, PpoTrainsFromFarmsOnTwoHosts) {
  if (const std::string why = EmulatedHosts::unavailable_reason(); !why.empty()) GTEST_SKIP() << why;
  if (!fs::exists(fs::path(VPF_BIN_DIR) / "vpf-train")) GTEST_SKIP() << "built without the trainer (no libtorch)";
  const fs::path dir = temp_dir("ppo");
  const std::string path = write_short_path(dir);
  const std::string checkpoint = short_sl_start("193");
  ASSERT_FALSE(checkpoint.empty());

  EmulatedHosts hosts(3);
  const std::vector<std::string> world = {"--path", path, "--max-steps", "20", "--off-track", "0.3", "--domain", "192"};
  auto farm_args = [&](const std::string& envs, const std::string& first) {
    std::vector<std::string> args = {"--envs", envs,        "--first-env-id",
                                     first,    "--log-dir", (dir / ("farm" + first)).string()};
    args.insert(args.end(), world.begin(), world.end());
    return args;
  };
  auto farm0 = hosts.start(0, "vpf-farm", farm_args("2", "0"));
  auto farm1 = hosts.start(1, "vpf-farm", farm_args("1", "2"));
  const fs::path out = dir / "ppo";
  auto trainer = hosts.start(2, "vpf-train",
                             {"ppo",
                              "--init",
                              checkpoint,
                              "--env-ids",
                              "0,1,2",
                              "--epochs",
                              "6",
                              "--buffer-size",
                              "48",
                              "--minibatch-size",
                              "16",
                              "--update-epochs",
                              "1",
                              "--path",
                              path,
                              "--max-steps",
                              "20",
                              "--threads",
                              "2",
                              "--domain",
                              "192",
                              "--out",
                              out.string(),
                              "--close-envs",
                              "--wait-timeout",
                              "60"});
  ASSERT_EQ(trainer->wait(seconds(180)), 0) << trainer->stderr_text();
  EXPECT_EQ(env_ids_in_episodes_csv(out / "ppo_episodes.csv"), (std::set<std::string>{"0", "1", "2"}));
  // --close-envs closed every env, so each farm ended by itself, without failures.
  ASSERT_EQ(farm0->wait(seconds(20)), 0) << farm0->stderr_text();
  ASSERT_EQ(farm1->wait(seconds(20)), 0) << farm1->stderr_text();
  EXPECT_NE(farm0->stdout_text().find("2 env(s), 0 restart(s), 0 failure(s)"), std::string::npos)
      << farm0->stdout_text();
  EXPECT_NE(farm0->stderr_text().find("ready: --env-ids 0,1"), std::string::npos) << farm0->stderr_text();
  fs::remove_all(dir);
}

TEST(SimFarm, AKilledEnvIsDroppedAndTakenBackWhenTheFarmRestartsIt) {
  if (const std::string why = EmulatedHosts::unavailable_reason(); !why.empty()) GTEST_SKIP() << why;
  if (!fs::exists(fs::path(VPF_BIN_DIR) / "vpf-train")) GTEST_SKIP() << "built without the trainer (no libtorch)";
  const fs::path dir = temp_dir("killed");
  const std::string path = write_short_path(dir);
  const std::string checkpoint = short_sl_start("193");
  ASSERT_FALSE(checkpoint.empty());
  EmulatedHosts hosts(2);
  auto farm = hosts.start(0, "vpf-farm",
                          {"--envs", "2", "--first-env-id", "0", "--restart", "--log-dir", (dir / "farm").string(),
                           "--path", path, "--max-steps", "20", "--off-track", "0.3", "--domain", "195"});
  const fs::path out = dir / "ppo";
  auto trainer = hosts.start(1, "vpf-train",
                             {"ppo",
                              "--init",
                              checkpoint,
                              "--env-ids",
                              "0,1",
                              "--epochs",
                              "40",
                              "--critic-epochs",
                              "2",
                              "--buffer-size",
                              "64",
                              "--minibatch-size",
                              "32",
                              "--update-epochs",
                              "1",
                              "--path",
                              path,
                              "--max-steps",
                              "20",
                              "--threads",
                              "2",
                              "--domain",
                              "195",
                              "--out",
                              out.string(),
                              "--close-envs",
                              "--wait-timeout",
                              "4"});
  // Once training runs with both envs (an episode of env 1 is in the log), env 1's process
  // dies. Killed before the trainer ever heard it, it would be an env that never answered,
  // not one lost: so wait for that, as long as a loaded machine needs.
  const fs::path episodes_csv = out / "ppo_episodes.csv";
  const auto training_with_both = [&] {
    return lines_in(episodes_csv) >= 5 && env_ids_in_episodes_csv(episodes_csv).count("1") == 1;
  };
  const auto deadline = std::chrono::steady_clock::now() + seconds(180);
  while (!training_with_both() && trainer->running() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(trainer->running()) << trainer->stderr_text();
  ASSERT_TRUE(training_with_both()) << "no episode of env 1 within 180 s: " << trainer->stderr_text();
  ASSERT_EQ(std::system("pkill -KILL -f -- '[-]-env-id 1 .*--domain 195'"), 0);
  ASSERT_EQ(trainer->wait(seconds(240)), 0) << trainer->stderr_text();
  const std::string err = trainer->stderr_text();
  EXPECT_NE(err.find("env 1 lost (silent 4 s while others answered)"), std::string::npos) << err;
  const size_t back = err.find("env 1 is back");
  ASSERT_NE(back, std::string::npos) << err;
  EXPECT_NE(err.find("(env 1)", back), std::string::npos) << "an episode of env 1 after it came back: " << err;
  EXPECT_NE(trainer->stdout_text().find("1 env loss(es)"), std::string::npos) << trainer->stdout_text();
  EXPECT_EQ(farm->wait(seconds(20)), 0) << farm->stderr_text();
  EXPECT_NE(farm->stderr_text().find("restarting env 1"), std::string::npos) << farm->stderr_text();
  fs::remove_all(dir);
}

// The rows of ppo_episodes.csv: their ppo_episode numbers, in order.
std::vector<int> ppo_episode_numbers(const fs::path& file) {
  std::ifstream in(file);
  std::vector<int> numbers;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) numbers.push_back(std::stoi(line.substr(0, line.find(','))));
  return numbers;
}

TEST(SimFarm, AKilledTrainerResumesOnAnotherHostFromItsLastCheckpoint) {
  if (const std::string why = EmulatedHosts::unavailable_reason(); !why.empty()) GTEST_SKIP() << why;
  if (!fs::exists(fs::path(VPF_BIN_DIR) / "vpf-train")) GTEST_SKIP() << "built without the trainer (no libtorch)";
  const fs::path dir = temp_dir("resume");
  const std::string path = write_short_path(dir);
  const std::string checkpoint = short_sl_start("193");
  ASSERT_FALSE(checkpoint.empty());
  EmulatedHosts hosts(3);
  auto farm = hosts.start(0, "vpf-farm",
                          {"--envs", "2", "--log-dir", (dir / "farm").string(), "--path", path, "--max-steps", "20",
                           "--off-track", "0.3", "--domain", "199"});
  const fs::path out = dir / "ppo";
  const std::vector<std::string> budget = {"--env-ids", "0,1",         "--epochs", "24",        "--path",
                                           path,        "--max-steps", "20",       "--threads", "2",
                                           "--domain",  "199",         "--out",    out.string()};
  std::vector<std::string> first = {"ppo", "--init",          checkpoint, "--buffer-size",   "32", "--minibatch-size",
                                    "16",  "--update-epochs", "1",        "--critic-epochs", "1",  "--checkpoint-every",
                                    "4"};
  first.insert(first.end(), budget.begin(), budget.end());
  auto killed = hosts.start(1, "vpf-train", first);
  // Killed once it has saved a checkpoint (`--checkpoint-every 4`) and run on past it.
  const auto newest_checkpoint = [&] {
    fs::path newest;
    std::error_code ignored;
    for (const auto& entry : fs::directory_iterator(out, ignored))
      if (entry.path().filename().string().rfind("actor_hybrid_epoch", 0) == 0 && entry.path() > newest)
        newest = entry.path();
    return newest;
  };
  const auto deadline = std::chrono::steady_clock::now() + seconds(120);
  while (newest_checkpoint().empty() && killed->running() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_FALSE(newest_checkpoint().empty()) << killed->stderr_text();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  killed->signal(SIGKILL);
  ASSERT_EQ(killed->wait(seconds(10)), 128 + SIGKILL);
  const fs::path saved = newest_checkpoint();
  const size_t rows_when_killed = ppo_episode_numbers(out / "ppo_episodes.csv").size();
  ASSERT_LT(std::stoi(saved.stem().string().substr(18)), 24) << "killed after the run's end: " << saved;

  std::vector<std::string> resumed = {"ppo", "--resume", saved.string(), "--close-envs"};
  resumed.insert(resumed.end(), budget.begin(), budget.end());
  auto trainer = hosts.start(2, "vpf-train", resumed);
  ASSERT_EQ(trainer->wait(seconds(180)), 0) << trainer->stderr_text();
  EXPECT_NE(trainer->stderr_text().find("resuming"), std::string::npos) << trainer->stderr_text();
  // One file for the whole run: the first trainer's episodes up to its checkpoint, then
  // the second's (what the first did after it is gone), without gaps or repeats.
  const std::vector<int> numbers = ppo_episode_numbers(out / "ppo_episodes.csv");
  std::vector<int> expected(24);
  for (int i = 0; i < 24; ++i) expected[i] = i;
  EXPECT_EQ(numbers, expected) << rows_when_killed << " rows when it was killed, resumed from " << saved;
  EXPECT_TRUE(fs::exists(out / "actor_hybrid_epoch0024.ckpt"));
  EXPECT_EQ(farm->wait(seconds(30)), 0) << farm->stderr_text();
  fs::remove_all(dir);
}

TEST(SimFarm, BadOptionsFailOnceAndABadPathIsReportedPerEnv) {
  std::string err;
  EXPECT_EQ(run_to_end("vpf-farm", {"--envs", "2", "--mode", "expert"}, &err), 2);
  EXPECT_NE(err.find("option '--mode' is not for a farm"), std::string::npos) << err;
  EXPECT_EQ(run_to_end("vpf-farm", {"--envs", "0"}, &err), 2);
  EXPECT_NE(err.find("'--envs' must be in [1, 256]"), std::string::npos) << err;
  EXPECT_EQ(run_to_end("vpf-farm", {"--envs", "2", "--robot", "ur5"}, &err), 2) << err;

  const fs::path dir = temp_dir("bad_path");
  std::string out;
  EXPECT_EQ(run_to_end("vpf-farm",
                       {"--envs", "2", "--first-env-id", "7", "--restart", "--path", (dir / "missing.csv").string(),
                        "--domain", "194", "--log-dir", dir.string()},
                       &err, &out, seconds(60)),
            1)
      << err;
  for (const char* env : {"env 7 exited with code", "env 8 exited with code"})
    EXPECT_NE(err.find(env), std::string::npos) << err;
  EXPECT_NE(err.find("missing.csv"), std::string::npos) << err;
  EXPECT_EQ(err.find("restarting"), std::string::npos) << "a failure at start is not restarted: " << err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vpf::testing
