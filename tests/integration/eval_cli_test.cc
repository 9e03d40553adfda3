// `vpf eval` as a user runs it, a separate process: the expert (oracle) follows a straight
// CSV path with ~0 mm error in both directions; a tiny checkpoint made by `vpf train sl`
// over real DDS runs closed loop and writes a valid eval JSON; `--compare` prints Table IV;
// bad checkpoints, paths and images, and a frame mismatch, exit 1 naming the file.
// --drive-env runs the same checkpoint against a `vpf sim --mode env` over DDS and gets the
// numbers of eval's own sim; an env that is not there is one clear error.
// DDS domains: 170 (the tiny checkpoint's sim + trainer), 171 (drive-env), 172 (no env),
// 173 (the gateway between vpf eval and the RSI emulator; RSI port 49664), 174 (vpf eval's
// own `vpf sim --mode env` children).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "tests/integration/child_process.h"
#include "tests/integration/gateway_test_support.h"
#include "tests/integration/suite_checkpoint.h"

namespace vpf::testing {
namespace {

namespace fs = std::filesystem;

const char* const kOwnSimDomain = "174";

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("vpf_eval_it_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// 40 cm straight along x, 1 cm between waypoints.
std::string write_straight_path(const fs::path& dir) {
  const fs::path file = dir / "straight.csv";
  std::ofstream out(file);
  out << "x_m,y_m\n";
  for (int i = 0; i <= 40; ++i) out << -0.2 + 0.01 * i << ",0.05\n";
  return file.string();
}

// A gentle S-curve, 30 waypoints 1.5 cm apart (the SL integration test's path).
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

std::vector<double> numbers_after(const std::string& text, const std::string& key) {
  std::vector<double> values;
  const std::regex pattern("\"" + key + "\"\\s*:\\s*(-?[0-9.eE+-]+)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern); it != std::sregex_iterator(); ++it)
    values.push_back(std::stod((*it)[1]));
  return values;
}

size_t count_of(const std::string& text, const std::string& needle) {
  size_t n = 0;
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

// One tiny checkpoint for the suite: 2 expert episodes of the short path over DDS, 1 epoch,
// trained in ctest's step before the cases (tests/integration/suite_checkpoint.h).
const std::string& suite_sl_checkpoint() {
  static const std::string file =
      suite_checkpoint("eval_cli_short_ep2both_epoch1", "sl/actor_sl_epoch0001.ckpt", [](const fs::path& dir) {
        const std::string path = write_short_path(dir);
        train_sl_on_expert({"--domain", "170", "--episodes", "2", "--epochs", "1", "--checkpoint-at", "0", "--threads",
                            "2", "--out", (dir / "sl").string(), "--quiet"},
                           {"--path", path, "--episodes", "2", "--direction", "both", "--domain", "170", "--quiet"});
      });
  return file;
}

TEST(SuiteCheckpoint, IsTrained) { EXPECT_FALSE(suite_sl_checkpoint().empty()) << "training the checkpoint failed"; }

class EvalCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { checkpoint_ = &suite_sl_checkpoint(); }
  void SetUp() override { ASSERT_FALSE(checkpoint_->empty()) << "the suite's checkpoint was not trained"; }
  static const std::string* checkpoint_;
};
const std::string* EvalCli::checkpoint_ = nullptr;

TEST_F(EvalCli, ExpertFollowsAStraightPathInBothDirections) {
  const fs::path dir = temp_dir("expert");
  const std::string path = write_straight_path(dir);
  const fs::path json = dir / "expert.json";
  std::string err, out;
  ASSERT_EQ(run_to_end("vpf",
                       {"eval", "--expert", "--path", path, "--runs", "2", "--json", json.string(), "--plots",
                        (dir / "plots").string(), "--domain", kOwnSimDomain},
                       &err, &out),
            0)
      << err;
  const std::string text = read_text(json);
  EXPECT_EQ(count_of(text, "\"direction\": \"+x\""), 1u) << text;
  EXPECT_EQ(count_of(text, "\"direction\": \"-x\""), 1u) << text;
  EXPECT_EQ(count_of(text, "\"completed\": true"), 2u) << text;
  const std::vector<double> errors = numbers_after(text, "mean_error_mm");
  ASSERT_EQ(errors.size(), 2u) << text;
  for (double e : errors) EXPECT_LT(e, 2.0) << text;
  EXPECT_NE(text.find("\"completion_rate\": 1"), std::string::npos) << text;
  // Progress per run on stderr, the summary on stdout, Fig. 8 and Fig. 9 as PNGs.
  EXPECT_NE(err.find("run 1/2 +x"), std::string::npos) << err;
  EXPECT_NE(err.find("run 2/2 -x"), std::string::npos) << err;
  EXPECT_NE(out.find("vpf eval summary: expert"), std::string::npos) << out;
  EXPECT_NE(out.find("completed  2/2"), std::string::npos) << out;
  for (const char* png : {"expert_trajectory.png", "expert_error.png", "expert_power_+x.png", "expert_power_-x.png"})
    EXPECT_GT(fs::file_size(dir / "plots" / png), 1000u) << png;
  fs::remove_all(dir);
}

TEST_F(EvalCli, TinyCheckpointRunsClosedLoopAndComparesWithTheExpert) {
  const fs::path dir = temp_dir("policy");
  const std::string path = write_short_path(dir);
  const fs::path policy_json = dir / "sl1.json", expert_json = dir / "expert.json";
  std::string err, out;
  ASSERT_EQ(run_to_end("vpf-eval",
                       {"--policy", *checkpoint_, "--path", path, "--runs", "2", "--json", policy_json.string(),
                        "--domain", kOwnSimDomain},
                       &err, &out),
            0)
      << err;
  EXPECT_NE(err.find("camera-frame actions"), std::string::npos) << err;
  const std::string text = read_text(policy_json);
  EXPECT_EQ(numbers_after(text, "mean_error_mm").size(), 2u) << text;
  EXPECT_NE(text.find("\"policy\": \"" + *checkpoint_ + "\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"summary\""), std::string::npos) << text;

  ASSERT_EQ(
      run_to_end("vpf-eval",
                 {"--expert", "--path", path, "--runs", "2", "--json", expert_json.string(), "--domain", kOwnSimDomain},
                 &err),
      0)
      << err;
  ASSERT_EQ(
      run_to_end("vpf", {"eval", "--compare", policy_json.string(), expert_json.string(), "--names", "SL-1,Expert"},
                 &err, &out),
      0)
      << err;
  EXPECT_NE(out.find("SL-1"), std::string::npos) << out;
  EXPECT_NE(out.find("Expert"), std::string::npos) << out;
  EXPECT_NE(out.find("median"), std::string::npos) << out;
  EXPECT_NE(out.find("IQR"), std::string::npos) << out;
  EXPECT_NE(out.find("p"), std::string::npos) << out;
  fs::remove_all(dir);
}

std::vector<std::string> strings_after(const std::string& text, const std::string& key) {
  std::vector<std::string> values;
  const std::regex pattern("\"" + key + "\"\\s*:\\s*\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern); it != std::sregex_iterator(); ++it)
    values.push_back((*it)[1]);
  return values;
}

TEST_F(EvalCli, DrivingAnEnvOverDdsGivesTheNumbersOfEvalsOwnSim) {
  const fs::path dir = temp_dir("drive_env");
  const std::string path = write_short_path(dir);
  ChildProcess env("vpf-sim", {"--mode", "env", "--env-id", "3", "--path", path, "--domain", "171", "--quiet"});
  const fs::path over_dds = dir / "env.json", local = dir / "local.json";
  std::string err, out;
  ASSERT_EQ(run_to_end("vpf-eval",
                       {"--policy", *checkpoint_, "--drive-env", "3", "--domain", "171", "--path", path, "--runs", "2",
                        "--json", over_dds.string(), "--plots", (dir / "plots").string(), "--close-env"},
                       &err, &out, std::chrono::seconds(90)),
            0)
      << err;
  EXPECT_EQ(env.wait(std::chrono::seconds(20)), 0) << "--close-env ends the env\n" << env.stderr_text();
  ASSERT_EQ(
      run_to_end("vpf-eval",
                 {"--policy", *checkpoint_, "--path", path, "--runs", "2", "--json", local.string(), "--domain", "171"},
                 &err),
      0)
      << err;
  const std::string remote_text = read_text(over_dds), local_text = read_text(local);
  // Same world, same seeds, same policy: the env's Eq. 10 distances are those of eval's own sim.
  const std::vector<double> remote_mm = numbers_after(remote_text, "mean_error_mm"),
                            local_mm = numbers_after(local_text, "mean_error_mm");
  ASSERT_EQ(remote_mm.size(), 2u) << remote_text;
  ASSERT_EQ(local_mm.size(), 2u) << local_text;
  for (size_t i = 0; i < 2; ++i) EXPECT_NEAR(remote_mm[i], local_mm[i], 1e-6) << "run " << i;
  EXPECT_EQ(numbers_after(remote_text, "steps"), numbers_after(local_text, "steps"));
  EXPECT_EQ(strings_after(remote_text, "end_reason"), strings_after(local_text, "end_reason"));
  const std::vector<double> remote_s = numbers_after(remote_text, "duration_s"),
                            local_s = numbers_after(local_text, "duration_s");
  ASSERT_GE(remote_s.size(), 2u);
  for (size_t i = 0; i < 2; ++i) EXPECT_NEAR(remote_s[i], local_s[i], 1e-6) << "run " << i;
  EXPECT_EQ(strings_after(remote_text, "env"), std::vector<std::string>{"env 3 on DDS domain 171"});
  EXPECT_EQ(strings_after(local_text, "env"), std::vector<std::string>{"vpf eval's own vpf sim --mode env"});
  // Per-step latencies, the policy's and the env's answer: one time per step of both runs each.
  ASSERT_EQ(numbers_after(remote_text, "p50_ms").size(), 2u) << remote_text;
  for (double p99_ms : numbers_after(remote_text, "p99_ms")) EXPECT_GT(p99_ms, 0.0);
  const std::vector<double> steps = numbers_after(remote_text, "steps");  // the two runs', then the latencies'
  ASSERT_EQ(steps.size(), 4u) << remote_text;
  EXPECT_NEAR(steps[2], steps[0] + steps[1], 0.5) << "the inference sample covers every step";
  EXPECT_NEAR(steps[3], steps[0] + steps[1], 0.5) << "the env_step sample covers every step";
  EXPECT_NE(out.find("inference  p50"), std::string::npos) << out;
  EXPECT_NE(out.find("env step   p50"), std::string::npos) << out;
  for (const char* png : {"env_trajectory.png", "env_error.png"})
    EXPECT_GT(fs::file_size(dir / "plots" / png), 1000u) << png;
  fs::remove_all(dir);
}

// The paper's real-robot test without the robot: checkpoint -> vpf eval -> DDS -> vpf gateway
// -> RSI -> the project's controller emulator. The gateway's camera is a still picture of a
// line along image up (A = 0: +x); the policy steps forward and the TCP follows the path.
TEST_F(EvalCli, ACheckpointDrivesTheRobotGateway) {
  const fs::path dir = temp_dir("gateway");
  const fs::path path = dir / "line.csv";  // 40 cm along workbench +x from its origin
  {
    std::ofstream out(path);
    out << "x_m,y_m\n";
    for (int i = 0; i <= 40; ++i) out << 0.01 * i << ",0\n";
  }
  const int port = 49664;
  const std::string config = write_gateway_config(
      "eval", port,
      "camera:\n  source: " + write_camera_image() + "\n  fps: 100\nenv:\n  path: " + path.string() +
          "\n  workbench_origin_mm: [500, 0]\n  heading: follow\n");  // as the checkpoint learnt
  auto gateway = start_gateway(config, 173, (dir / "gateway.json").string());
  EmulatorThread emulator(emulator_for(port), 15000);
  const fs::path json = dir / "robot.json";
  std::string err, out;
  const int code = run_to_end("vpf-eval",
                              {"--policy", *checkpoint_, "--drive-env", "0", "--domain", "173", "--path", path.string(),
                               "--runs", "2", "--max-steps", "4", "--json", json.string()},
                              &err, &out, std::chrono::seconds(60));
  emulator.stop();
  emulator.join();
  ASSERT_EQ(code, 0) << err << gateway->stderr_text();
  const std::string text = read_text(json);
  EXPECT_EQ(numbers_after(text, "steps").size(), 4u) << text;  // 2 runs + the two latencies' counts
  EXPECT_EQ(strings_after(text, "end_reason"), (std::vector<std::string>{"step_limit", "step_limit"})) << text;
  for (double mm : numbers_after(text, "mean_error_mm")) EXPECT_LT(mm, 5.0) << text;
  EXPECT_EQ(strings_after(text, "env"), std::vector<std::string>{"env 0 on DDS domain 173"});
  EXPECT_GT(emulator.tcp().x_mm, 530.0) << "8 steps forward along +x moved the robot";
  EXPECT_NEAR(emulator.tcp().y_mm, 0.0, 3.0);
  gateway->signal(SIGTERM);
  EXPECT_EQ(gateway->wait(std::chrono::seconds(10)), 0) << gateway->stderr_text();
  fs::remove_all(dir);
}

TEST_F(EvalCli, DrivingAnEnvThatIsNotThereIsOneClearError) {
  std::string err;
  EXPECT_EQ(run_to_end("vpf-eval",
                       {"--policy", *checkpoint_, "--drive-env", "9", "--domain", "172", "--env-wait", "2", "--runs",
                        "1", "--quiet"},
                       &err),
            1);
  EXPECT_NE(err.find("--drive-env 9"), std::string::npos) << err;
  EXPECT_NE(err.find("domain 172"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  // The env's own options shape its world: given to eval, they are a usage error.
  EXPECT_EQ(run_to_end("vpf-eval", {"--policy", *checkpoint_, "--drive-env", "0", "--realism", "kr6-rsi"}, &err), 2);
  EXPECT_NE(err.find("--realism"), std::string::npos) << err;
}

// One line on stderr naming the file, exit status 1.
void expect_one_error_naming(std::vector<std::string> args, const std::string& name) {
  if (args[0] != "--compare") args.insert(args.end(), {"--domain", kOwnSimDomain});
  std::string err;
  EXPECT_EQ(run_to_end("vpf-eval", args, &err, nullptr, std::chrono::seconds(30)), 1) << err;
  EXPECT_NE(err.find(name), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

TEST_F(EvalCli, BadCheckpointPathOrImageExitOneNamingTheFile) {
  const fs::path dir = temp_dir("bad");
  const std::string path = write_straight_path(dir);
  const fs::path broken = dir / "broken.ckpt";
  std::ofstream(broken) << "VPFCKPT\nnot really";
  expect_one_error_naming({"--policy", broken.string(), "--path", path, "--runs", "1"}, broken.string());
  const std::string missing_ckpt = (dir / "missing.ckpt").string();
  expect_one_error_naming({"--policy", missing_ckpt, "--path", path}, missing_ckpt);
  const std::string missing_path = (dir / "no_such_path.csv").string();
  expect_one_error_naming({"--expert", "--path", missing_path}, missing_path);
  const fs::path garbage_png = dir / "bench.png";
  std::ofstream(garbage_png) << "not a png";
  expect_one_error_naming({"--expert", "--path", path, "--workbench-image", garbage_png.string()},
                          garbage_png.string());
  const std::string missing_png = (dir / "missing.png").string();
  expect_one_error_naming({"--expert", "--path", path, "--workbench-image", missing_png}, missing_png);
  const std::string missing_json = (dir / "missing.json").string();
  expect_one_error_naming({"--compare", missing_json, missing_json}, missing_json);
  fs::remove_all(dir);
}

TEST_F(EvalCli, ActionFrameMismatchIsRefused) {
  const fs::path dir = temp_dir("frame");
  std::string err;
  EXPECT_EQ(run_to_end("vpf-eval",
                       {"--policy", *checkpoint_, "--path", write_straight_path(dir), "--heading", "fixed",
                        "--action-frame", "workbench", "--domain", kOwnSimDomain},
                       &err),
            1);
  EXPECT_NE(err.find(*checkpoint_), std::string::npos) << err;
  EXPECT_NE(err.find("--action-frame camera"), std::string::npos) << err;
  fs::remove_all(dir);
}

TEST_F(EvalCli, UsageErrorsExitTwo) {
  std::string err;
  EXPECT_EQ(run_to_end("vpf-eval", {"--runs", "2"}, &err), 2);
  EXPECT_NE(err.find("--policy"), std::string::npos) << err;
  EXPECT_EQ(run_to_end("vpf-eval", {"--expert", "--episodes", "3"}, &err), 2);
  EXPECT_NE(err.find("--runs"), std::string::npos) << err;
  EXPECT_EQ(run_to_end("vpf-eval", {"--expert", "--runs", "0"}, &err), 2);
  EXPECT_NE(err.find("--runs"), std::string::npos) << err;
}

// Evaluation and training run on DDS: their programs link no simulation (no SimWorld, no
// Bullet); the sim itself does, which shows the listing is real.
TEST(TrainerBuild, LinksNoSimulationCode) {
  const auto symbols_of = [](const std::string& program) {
    const fs::path listing = fs::temp_directory_path() / ("vpf_nm_" + std::to_string(getpid()) + "_" + program);
    const std::string command = "nm -C " + std::string(VPF_BIN_DIR) + "/" + program + " > " + listing.string();
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    const std::string text = read_text(listing);
    fs::remove(listing);
    return text;
  };
  EXPECT_NE(symbols_of("vpf-sim").find("vpf::sim::SimWorld::apply"), std::string::npos);
  for (const char* program : {"vpf-eval", "vpf-train"}) {
    const std::string symbols = symbols_of(program);
    EXPECT_GT(symbols.size(), 1000u) << program;
    EXPECT_EQ(symbols.find("vpf::sim::SimWorld"), std::string::npos) << program << " links the simulation";
    EXPECT_EQ(symbols.find("btMultiBody"), std::string::npos) << program << " links Bullet";
  }
}

}  // namespace
}  // namespace vpf::testing
