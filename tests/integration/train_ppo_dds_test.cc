// `vpf train ppo` drives two live `vpf sim --mode env` processes over real DDS from a
// tiny SL checkpoint (made here by `vpf train sl` on a short expert run): it completes,
// writes both CSV logs, the Fig. 6b PNG and checkpoints, and the actor's weights move.
// No env answering and a bad checkpoint fail with one clear line.
// DDS domains: 160 (SL), 161 (PPO), 162 (no env), 163 (the critic learns), 164 (the
// asymmetric critic: vpf/path_state from the sim, paired with each observation).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "tests/integration/child_process.h"
#include "tests/integration/short_ppo_setup.h"

namespace vpf::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
  return fields;
}

const char* const kSlDomain = "160";

TEST(SuiteCheckpoint, IsTrained) {
  EXPECT_FALSE(short_sl_start(kSlDomain).empty()) << "training the checkpoint failed";
}

class TrainPpoDds : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("vpf_ppo_it_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = write_short_path(dir_);
    // The tiny SL checkpoint PPO starts from, trained in ctest's step before the cases.
    checkpoint_ = short_sl_start(kSlDomain);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  void SetUp() override { ASSERT_TRUE(fs::exists(checkpoint_)) << "the suite's checkpoint was not trained"; }

  // The critic tests' short run: one env on the test's path, 12 episodes of at most 20 steps,
  // buffers of 32, one actor pass per update.
  static std::vector<std::string> short_env_args(const std::string& domain, const std::string& env_id) {
    return {"--mode", "env",      "--path", path_,     "--max-steps", "20",  "--off-track",
            "0.3",    "--domain", domain,   "--quiet", "--env-id",    env_id};
  }
  static std::vector<std::string> short_ppo_args(const std::string& domain, const std::string& env_id,
                                                 const fs::path& out, const std::vector<std::string>& extra) {
    std::vector<std::string> args = {
        "train",         "ppo", "--init",           checkpoint_, "--env-ids",       env_id, "--epochs", "12",
        "--buffer-size", "32",  "--minibatch-size", "16",        "--update-epochs", "1",    "--path",   path_,
        "--max-steps",   "20",  "--threads",        "2",         "--domain",        domain, "--out",    out.string(),
        "--close-envs"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }

  static inline fs::path dir_;
  static inline std::string path_, checkpoint_;
};

TEST_F(TrainPpoDds, TwoEnvsFillTheBufferAndTheActorLearns) {
  const std::vector<std::string> env_args = {"--mode",      "env", "--path",   path_, "--max-steps", "20",
                                             "--off-track", "0.3", "--domain", "161", "--quiet"};
  std::vector<std::string> a1 = env_args, a2 = env_args;
  a1.insert(a1.end(), {"--env-id", "1"});
  a2.insert(a2.end(), {"--env-id", "2"});
  ChildProcess env1("vpf-sim", a1), env2("vpf-sim", a2);
  const fs::path out = dir_ / "ppo";
  std::string err, stdout_text;
  const int code = run_to_end("vpf",
                              {"train",
                               "ppo",
                               "--init",
                               checkpoint_,
                               "--env-ids",
                               "1,2",
                               "--epochs",
                               "4",
                               "--buffer-size",
                               "64",
                               "--minibatch-size",
                               "16",
                               "--path",
                               path_,
                               "--max-steps",
                               "20",
                               "--critic-warmup",
                               "0",
                               "--checkpoint-every",
                               "2",
                               "--threads",
                               "2",
                               "--domain",
                               "161",
                               "--out",
                               out.string(),
                               "--close-envs",
                               "--wait-timeout",
                               "30"},
                              &err, &stdout_text, std::chrono::seconds(150));
  ASSERT_EQ(code, 0) << err;
  EXPECT_EQ(env1.wait(std::chrono::seconds(20)), 0) << env1.stderr_text();  // --close-envs ended them
  EXPECT_EQ(env2.wait(std::chrono::seconds(20)), 0) << env2.stderr_text();
  EXPECT_NE(err.find("fresh critic"), std::string::npos) << err;
  EXPECT_NE(err.find("ETA"), std::string::npos) << err;

  // One row per episode, from both envs; every step limited to 20.
  const std::vector<std::string> episodes = lines_of(out / "ppo_episodes.csv");
  ASSERT_EQ(episodes.size(), 5u) << err;
  EXPECT_EQ(episodes[0], "ppo_episode,env_id,env_episode,return,steps,mean_distance_m,end_reason,env_return");
  std::set<std::string> envs;
  int64_t steps = 0;
  for (size_t i = 1; i < episodes.size(); ++i) {
    const auto f = fields_of(episodes[i]);
    ASSERT_EQ(f.size(), 8u) << episodes[i];
    EXPECT_EQ(f[3], f[7]) << "--reward eq9: the learner's return is the env's";
    EXPECT_EQ(f[0], std::to_string(i - 1));
    envs.insert(f[1]);
    EXPECT_LE(std::stoi(f[4]), 20);
    steps += std::stoi(f[4]);
  }
  EXPECT_EQ(envs, (std::set<std::string>{"1", "2"}));
  // One row per update: full buffers of 64, then the leftover if >= one minibatch.
  const std::vector<std::string> updates = lines_of(out / "ppo_log.csv");
  ASSERT_GE(updates.size(), 2u);
  EXPECT_EQ(fields_of(updates[0])[7], "approx_kl");
  EXPECT_EQ(fields_of(updates[1])[3], steps >= 64 ? "64" : std::to_string(steps));
  EXPECT_EQ(fields_of(updates[1])[12], "1e-06");  // paper §5 actor rate before episode 150

  const fs::path png = out / "ppo_rewards.png";
  ASSERT_TRUE(fs::exists(png));
  std::ifstream png_in(png, std::ios::binary);
  std::string magic(8, '\0');
  png_in.read(magic.data(), 8);
  EXPECT_EQ(magic, "\x89PNG\r\n\x1a\n");
  for (const char* name : {"actor_hybrid_epoch0004.ckpt", "actor_hybrid_final.ckpt"})
    EXPECT_TRUE(fs::exists(out / name)) << name;
  // Weights moved: the summary measures them against the init checkpoint.
  const size_t at = stdout_text.find("actor weights moved ");
  ASSERT_NE(at, std::string::npos) << stdout_text;
  EXPECT_GT(std::stod(stdout_text.substr(at + 20)), 0.0) << stdout_text;

  // Resume from the final checkpoint to 5 episodes: the logs continue, not restart.
  ChildProcess env3("vpf-sim", a1);
  ASSERT_EQ(run_to_end("vpf-train",
                       {"ppo", "--resume", (out / "actor_hybrid_final.ckpt").string(), "--env-ids", "1", "--epochs",
                        "5", "--threads", "2", "--domain", "161", "--out", out.string(), "--close-envs", "--quiet"},
                       &err, nullptr, std::chrono::seconds(120)),
            0)
      << err;
  const std::vector<std::string> resumed = lines_of(out / "ppo_episodes.csv");
  ASSERT_EQ(resumed.size(), 6u);
  EXPECT_EQ(fields_of(resumed[5])[0], "4");
  EXPECT_TRUE(fs::exists(out / "actor_hybrid_epoch0005.ckpt"));
}

// At the default critic settings (ValueNorm, 8 critic epochs at 3e-4, warm-up, completion
// bootstrapped) a short run's explained variance rises from ~0 to above 0.5: the critic
// learns the returns it is given.
TEST_F(TrainPpoDds, TheCriticLearnsWithinAFewUpdates) {
  ChildProcess env("vpf-sim", short_env_args("163", "3"));
  const fs::path out = dir_ / "critic";
  std::string err;
  ASSERT_EQ(run_to_end("vpf", short_ppo_args("163", "3", out, {}), &err, nullptr, std::chrono::seconds(200)), 0) << err;
  EXPECT_NE(err.find("critic warm-up, actor frozen"), std::string::npos) << err;
  EXPECT_NE(err.find("explained variance"), std::string::npos) << err;
  const std::vector<std::string> rows = lines_of(out / "ppo_log.csv");
  ASSERT_GE(rows.size(), 6u) << err;  // header + 240 steps / 32 = 7 updates
  const std::vector<std::string> header = fields_of(rows[0]);
  const auto column = [&](const std::string& name) {
    const auto at = std::find(header.begin(), header.end(), name);
    EXPECT_NE(at, header.end()) << name;
    return static_cast<size_t>(at - header.begin());
  };
  const size_t ev = column("explained_variance"), trained = column("actor_trained");
  const size_t loss_before = column("critic_loss_before"), loss_after = column("critic_loss_after");
  for (const char* name : {"advantage_sd", "adv_noise_corr_x", "adv_noise_corr_y", "off_best_share", "actor_step_l2",
                           "actor_moved_l2", "explained_variance_after"})
    column(name);
  const std::vector<std::string> first = fields_of(rows[1]), last = fields_of(rows.back());
  EXPECT_EQ(first[trained], "0");  // a fresh critic's warm-up
  EXPECT_EQ(last[trained], "1");
  EXPECT_LT(std::stod(first[ev]), 0.2) << rows[1];  // a fresh critic explains nothing yet
  EXPECT_GT(std::stod(last[ev]), 0.5) << rows.back();
  EXPECT_LT(std::stod(first[loss_after]), std::stod(first[loss_before])) << rows[1];
  EXPECT_TRUE(fs::exists(out / "ppo_diagnostics.png"));
  EXPECT_EQ(env.wait(std::chrono::seconds(20)), 0) << env.stderr_text();
}

// --critic-input image+state: the trainer pairs each observation with the sim's vpf/path_state
// (a run that did not would wait and fail), the critic learns the returns, and a checkpoint
// with such a critic refuses to start a run whose critic would see the image alone.
TEST_F(TrainPpoDds, TheAsymmetricCriticSeesThePathState) {
  ChildProcess env("vpf-sim", short_env_args("164", "4"));
  const fs::path out = dir_ / "asymmetric";
  std::string err;
  ASSERT_EQ(
      run_to_end("vpf", short_ppo_args("164", "4", out, {"--critic-input", "image+state", "--wait-timeout", "20"}),
                 &err, nullptr, std::chrono::seconds(200)),
      0)
      << err;
  EXPECT_NE(err.find("fresh critic (sees image+state)"), std::string::npos) << err;
  const std::vector<std::string> rows = lines_of(out / "ppo_log.csv");
  ASSERT_GE(rows.size(), 6u) << err;
  const std::vector<std::string> header = fields_of(rows[0]);
  const size_t ev = static_cast<size_t>(std::find(header.begin(), header.end(), "explained_variance") - header.begin());
  ASSERT_LT(ev, header.size());
  EXPECT_LT(std::stod(fields_of(rows[1])[ev]), 0.2) << rows[1];
  EXPECT_GT(std::stod(fields_of(rows.back())[ev]), 0.5) << rows.back();
  EXPECT_EQ(env.wait(std::chrono::seconds(20)), 0) << env.stderr_text();

  EXPECT_EQ(run_to_end("vpf-train",
                       {"ppo", "--init", (out / "actor_hybrid_final.ckpt").string(), "--env-ids", "4", "--domain",
                        "164", "--out", (dir_ / "mismatch").string(), "--quiet"},
                       &err, nullptr, std::chrono::seconds(60)),
            1);
  EXPECT_NE(err.find("its critic sees 'image+state', not 'image' (--critic-input)"), std::string::npos) << err;
}

TEST_F(TrainPpoDds, NoEnvAnsweringNamesTheEnvsAndTheDomain) {
  std::string err;
  EXPECT_EQ(run_to_end("vpf-train",
                       {"ppo", "--init", checkpoint_, "--env-ids", "7,8", "--domain", "162", "--wait-timeout", "2",
                        "--out", (dir_ / "none").string(), "--quiet"},
                       &err, nullptr, std::chrono::seconds(60)),
            1);
  EXPECT_NE(err.find("env id(s) 7, 8"), std::string::npos) << err;
  EXPECT_NE(err.find("domain 162"), std::string::npos) << err;
  // The start-up lines (checkpoint, scaling, config) come first; then exactly one error line.
  size_t errors = 0;
  for (size_t at = err.find("error:"); at != std::string::npos; at = err.find("error:", at + 1)) ++errors;
  EXPECT_EQ(errors, 1u) << err;
  EXPECT_NE(err.rfind("vpf train ppo: error: no answer from env id(s) 7, 8"), std::string::npos) << err;
}

TEST_F(TrainPpoDds, BadCheckpointAndBadUsage) {
  const fs::path bad = dir_ / "broken.ckpt";
  std::ofstream(bad) << "VPFCKPT\nnope";
  std::string err;
  EXPECT_EQ(
      run_to_end("vpf-train", {"ppo", "--init", bad.string(), "--domain", "162", "--out", (dir_ / "b").string()}, &err),
      1);
  EXPECT_NE(err.find(bad.string()), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(
      run_to_end("vpf-train", {"ppo", "--init", checkpoint_, "--minibatch-size", "99", "--buffer-size", "64"}, &err),
      2);
  EXPECT_NE(err.find("--minibatch-size"), std::string::npos) << err;
  EXPECT_EQ(run_to_end("vpf-train", {"ppo", "--env-ids", "0"}, &err), 2);  // neither --init nor --resume
  EXPECT_EQ(run_to_end("vpf-train", {"hybrid", "--epochs", "3"}, &err), 2);
  EXPECT_NE(err.find("--sl-epochs"), std::string::npos) << err;
}

}  // namespace
}  // namespace vpf::testing
