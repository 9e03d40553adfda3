// The robot loop without hardware, each part a real process: a checkpoint -> vpf eval
// --drive-env -> DDS -> vpf gateway -> RSI -> the project's controller emulator ->
// vpf/robot_state -> the camera twin (vpf sim --mode camera) -> vpf/camera_frame -> the
// gateway -> vpf/observation. The TCP follows the path about as well as the same checkpoint
// does in vpf's own simulation. A camera that stops brakes the arm and ends the run with one
// clear error; a checkpoint trained under other conventions is refused by eval and by the
// gateway itself.
// DDS domains: 180 (training the checkpoint, then eval's own sims), 181-183 and 208 (one gateway each); RSI ports
// 49665-49667, 49669.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "pipeline/participant.h"
#include "pipeline/reader.h"
#include "pipeline/writer.h"
#include "robot_gateway/rsi/kr6_cell.h"
#include "tests/integration/child_process.h"
#include "tests/integration/dds_test_support.h"
#include "tests/integration/gateway_test_support.h"
#include "tests/integration/suite_checkpoint.h"

namespace vpf::testing {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("vpf_robot_loop_" + std::to_string(getpid()) + "_" + name);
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

std::vector<double> numbers_after(const std::string& text, const std::string& key) {
  std::vector<double> values;
  const std::regex pattern("\"" + key + "\"\\s*:\\s*(-?[0-9.eE+-]+)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern); it != std::sregex_iterator(); ++it)
    values.push_back(std::stod((*it)[1]));
  return values;
}

// 36 cm from the workbench origin along +x with a gentle bend (no slope at the start, so the
// emulator's A = 0 faces along it): where the emulated robot starts, the path starts.
std::string write_bend_path(const fs::path& dir) {
  const fs::path file = dir / "bend.csv";
  std::ofstream out(file);
  out << "x_m,y_m\n";
  for (int i = 0; i <= 24; ++i) {
    const double x = 0.015 * i;
    out << x << "," << 0.03 * (1 - std::cos(5.0 * x)) << "\n";
  }
  return file.string();
}

// One checkpoint for the file's test cases (each runs as its own process; they never overlap,
// see tests/integration/CMakeLists.txt), trained in ctest's step before them
// (tests/integration/suite_checkpoint.h): SL (--precision auto, 10 epochs) from 2 expert
// episodes of the bend (+x, -x) with 3 corrective samples per step, over DDS, so it records
// the sim's conventions. About 25 s on a Zen 5 (bf16), longer in fp32.
const std::string& checkpoint() {
  static const std::string file =
      suite_checkpoint("robot_loop_ep2both_corr3", "sl/actor_sl_epoch0010.ckpt", [](const fs::path& dir) {
        const std::string path = write_bend_path(dir);
        train_sl_on_expert({"--domain", "180", "--episodes", "2", "--epochs", "10", "--checkpoint-at", "0", "--threads",
                            "2", "--precision", "auto", "--out", (dir / "sl").string(), "--quiet"},
                           {"--path", path, "--episodes", "2", "--direction", "both", "--corrective", "3", "--domain",
                            "180", "--quiet"});
      });
  return file;
}

TEST(SuiteCheckpoint, IsTrained) { EXPECT_TRUE(fs::exists(checkpoint())) << "training the suite's checkpoint failed"; }

// A gateway whose pictures come over DDS, its RSI port and domain, and extra env lines.
std::string dds_camera_config(const std::string& name, int port, const std::string& path,
                              const std::string& env_extra) {
  return write_gateway_config(name, port,
                              "camera:\n  source: dds\n  frame_timeout_s: 0.5\nenv:\n  path: " + path +
                                  "\n  workbench_origin_mm: [500, 0]\n  step_timeout_s: 5\n" + env_extra);
}

class RobotLoop : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(fs::exists(checkpoint())) << "the suite's checkpoint was not trained"; }
};

double mean_of(const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  return values.empty() ? 0 : sum / values.size();
}

// The checkpoint's mean error per run (+x, -x) in vpf's own simulation, with `sim_args`.
std::vector<double> sim_errors_mm(const fs::path& dir, const std::string& path, std::vector<std::string> sim_args) {
  std::string err, out;
  const fs::path sim_json = dir / "sim.json";
  std::vector<std::string> args = {"--policy", checkpoint(),      "--path",  path,       "--runs", "2",
                                   "--json",   sim_json.string(), "--quiet", "--domain", "180"};
  args.insert(args.end(), sim_args.begin(), sim_args.end());
  EXPECT_EQ(run_to_end("vpf-eval", args, &err, &out, std::chrono::seconds(90)), 0) << err;
  return numbers_after(read_text(sim_json), "mean_error_mm");
}

struct RobotLoopRun {
  std::string json;     // vpf eval's --json
  double end_x_mm = 0;  // where the emulator's TCP ended
  bool ok = false;
};

// The same checkpoint on the robot loop: a gateway (heading follow, `env_extra` appended to
// its env section), the emulator's arm, the camera twin with `camera_args`, two runs.
RobotLoopRun robot_loop_run(const fs::path& dir, const std::string& path, const std::string& name, int port,
                            uint32_t domain, const std::string& env_extra, std::vector<std::string> camera_args) {
  auto gateway = start_gateway(dds_camera_config(name, port, path, "  heading: follow\n" + env_extra), domain,
                               (dir / "gateway.json").string());
  EmulatorThread emulator(emulator_for(port), 60000);
  std::vector<std::string> twin = {
      "--mode", "camera", "--env-id", "0", "--path", path, "--domain", std::to_string(domain), "--quiet"};
  twin.insert(twin.end(), camera_args.begin(), camera_args.end());
  ChildProcess camera("vpf-sim", twin);
  const fs::path robot_json = dir / "robot.json";
  std::string err, out;
  const int code = run_to_end("vpf-eval",
                              {"--policy", checkpoint(), "--drive-env", "0", "--domain", std::to_string(domain),
                               "--path", path, "--runs", "2", "--direction", "both", "--json", robot_json.string()},
                              &err, &out, std::chrono::seconds(150));
  camera.signal(SIGTERM);
  EXPECT_EQ(camera.wait(std::chrono::seconds(10)), 0) << camera.stderr_text();
  gateway->signal(SIGTERM);
  EXPECT_EQ(gateway->wait(std::chrono::seconds(10)), 0) << gateway->stderr_text();
  emulator.stop();
  emulator.join();
  EXPECT_EQ(code, 0) << err << gateway->stderr_text();
  return {read_text(robot_json), emulator.tcp().x_mm, code == 0};
}

// Two runs, +x then -x, as `vpf eval --direction both` does: before each the gateway drives
// the TCP to the run's start (env.move_to_start), as vpf sim starts its episodes there.
TEST_F(RobotLoop, TheTcpFollowsThePathAsInTheSimulation) {
  const fs::path dir = temp_dir("follow");
  const std::string path = write_bend_path(dir);
  const std::vector<double> sim_mm = sim_errors_mm(dir, path, {});
  ASSERT_EQ(sim_mm.size(), 2u);
  const RobotLoopRun robot = robot_loop_run(dir, path, "loop", 49665, 181, "", {});
  ASSERT_TRUE(robot.ok);
  const std::string& text = robot.json;
  const std::vector<double> robot_mm = numbers_after(text, "mean_error_mm");
  ASSERT_EQ(robot_mm.size(), 2u) << text;
  EXPECT_LE(mean_of(robot_mm), 1.5 * mean_of(sim_mm) + 1.0)
      << "robot " << robot_mm[0] << ", " << robot_mm[1] << " mm vs sim " << sim_mm[0] << ", " << sim_mm[1] << " mm";
  for (double steps : numbers_after(text, "steps")) EXPECT_GT(steps, 10) << text;
  // The -x run ended at the path's start again (workbench (0, 0) is the base's (500, 0) mm).
  EXPECT_NEAR(robot.end_x_mm, 500.0, 20.0);
  const std::string summary = read_text(dir / "gateway.json");
  EXPECT_GT(summary_value(summary, "camera_frames"), 10) << summary;
  EXPECT_EQ(summary_value(summary, "camera_stops"), 0) << summary;
  EXPECT_EQ(summary_value(summary, "episodes"), 2) << summary;
  fs::remove_all(dir);
}

// The same policy in vpf's realistic cell and on the robot loop (the gateway, the emulator's
// arm, the camera twin with the same camera effects). Settle: kr6-rsi is the shipped gateway,
// so its mean error predicts the loop's within 20 % (and 0.3 mm, for runs whose error is a
// millimetre or two); stream: kr6-rsi-stream against gateway_stream.yaml's limits, within
// 50 % (the loop's camera frames come at 60 fps, the sim's image is always 22 ms old). The
// cells' per-episode draws (mount and light jitter) are off in both: the sim's episode seeds
// are not the camera twin's.
void expect_cell_predicts_robot_loop(const std::string& profile, const std::string& gateway_env, double tolerance,
                                     int port) {
  const fs::path dir = temp_dir(profile);
  const std::string path = write_bend_path(dir);
  const std::string realism = profile + ":mount_jitter_m=0,mount_jitter_rad=0,light_jitter=0";
  const std::vector<double> sim_mm = sim_errors_mm(dir, path, {"--realism", realism});
  ASSERT_EQ(sim_mm.size(), 2u);
  const RobotLoopRun robot = robot_loop_run(dir, path, profile, port, 208, gateway_env, {"--realism", realism});
  ASSERT_TRUE(robot.ok);
  const std::vector<double> robot_mm = numbers_after(robot.json, "mean_error_mm");
  ASSERT_EQ(robot_mm.size(), 2u);
  std::printf("%s: sim %.2f, %.2f mm; robot loop %.2f, %.2f mm (mean error, +x, -x)\n", profile.c_str(), sim_mm[0],
              sim_mm[1], robot_mm[0], robot_mm[1]);
  EXPECT_LE(std::abs(mean_of(robot_mm) - mean_of(sim_mm)), tolerance * mean_of(sim_mm) + 0.3)
      << profile << ": robot " << robot_mm[0] << ", " << robot_mm[1] << " mm vs sim " << sim_mm[0] << ", " << sim_mm[1]
      << " mm";
  fs::remove_all(dir);
}

TEST_F(RobotLoop, TheErrorInTheKr6RsiCellPredictsTheRobotLoops) {
  expect_cell_predicts_robot_loop("kr6-rsi", "", 0.2, 49669);
}

TEST_F(RobotLoop, TheErrorInTheKr6RsiStreamCellPredictsTheStreamingRobotLoops) {
  char limits[300];  // gateway_stream.yaml's (robot_gateway/rsi/kr6_cell.h)
  std::snprintf(limits, sizeof limits,
                "  motion: stream\nlimits:\n  max_speed_m_s: %g\n  max_accel_m_s2: %g\n  max_turn_deg_s: %g\n"
                "  max_turn_accel_deg_s2: %g\n",
                gateway::kKr6RsiStream.max_speed_m_s, gateway::kKr6RsiStream.max_accel_m_s2,
                gateway::kKr6RsiStream.max_turn_deg_s, gateway::kKr6RsiStream.max_turn_accel_deg_s2);
  expect_cell_predicts_robot_loop("kr6-rsi-stream", limits, 0.5, 49669);
}

TEST_F(RobotLoop, ACameraThatStopsBrakesTheArmAndIsOneClearError) {
  const fs::path dir = temp_dir("camera_stop");
  const std::string path = write_bend_path(dir);
  const int port = 49666;
  auto gateway =
      start_gateway(dds_camera_config("stop", port, path, "  heading: follow\n"), 182, (dir / "gateway.json").string());
  EmulatorThread emulator(emulator_for(port), 60000);
  auto camera = std::make_unique<ChildProcess>(
      "vpf-sim",
      std::vector<std::string>{"--mode", "camera", "--env-id", "0", "--path", path, "--domain", "182", "--quiet"});
  ChildProcess eval("vpf-eval", {"--policy", checkpoint(), "--drive-env", "0", "--domain", "182", "--path", path,
                                 "--runs", "1", "--direction", "+x", "--env-wait", "20", "--quiet"});
  // The camera dies once the arm has moved a few steps along the path.
  for (int i = 0; i < 600 && emulator.tcp().x_mm < 540; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_GE(emulator.tcp().x_mm, 540) << gateway->stderr_text();
  camera->signal(SIGKILL);
  camera->wait(std::chrono::seconds(5));
  EXPECT_EQ(eval.wait(std::chrono::seconds(30)), 1);
  const std::string err = eval.stderr_text();
  EXPECT_NE(err.find("stopped episode"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  // At rest where the camera stopped: well short of the path's end (36 cm).
  const double stopped_x_mm = emulator.tcp().x_mm;
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_NEAR(emulator.tcp().x_mm, stopped_x_mm, 0.5) << "the arm keeps still";
  EXPECT_LT(stopped_x_mm, 500 + 300.0);
  gateway->signal(SIGTERM);
  EXPECT_EQ(gateway->wait(std::chrono::seconds(10)), 0) << gateway->stderr_text();
  emulator.stop();
  emulator.join();
  EXPECT_NE(gateway->stderr_text().find("no camera frame"), std::string::npos) << gateway->stderr_text();
  EXPECT_NE(gateway->stderr_text().find("braking"), std::string::npos) << gateway->stderr_text();
  const std::string summary = read_text(dir / "gateway.json");
  EXPECT_EQ(summary_value(summary, "camera_stops"), 1) << summary;
  EXPECT_GT(summary_value(summary, "steps"), 1) << summary;

  // No camera at all: the first observation never comes, and that is one clear error too.
  std::string none_err;
  auto gateway2 = start_gateway(dds_camera_config("stop2", port, path, "  heading: follow\n"), 182,
                                (dir / "gateway2.json").string());
  EmulatorThread emulator2(emulator_for(port), 60000);
  EXPECT_EQ(run_to_end("vpf-eval",
                       {"--policy", checkpoint(), "--drive-env", "0", "--domain", "182", "--path", path, "--runs", "1",
                        "--direction", "+x", "--env-wait", "20", "--quiet"},
                       &none_err, nullptr, std::chrono::seconds(60)),
            1);
  EXPECT_NE(none_err.find("before its first observation"), std::string::npos) << none_err;
  gateway2->signal(SIGTERM);
  EXPECT_EQ(gateway2->wait(std::chrono::seconds(10)), 0) << gateway2->stderr_text();
  emulator2.stop();
  emulator2.join();
  fs::remove_all(dir);
}

TEST_F(RobotLoop, ACheckpointOfOtherConventionsIsRefusedByEvalAndByTheGateway) {
  const fs::path dir = temp_dir("conventions");
  const std::string path = write_bend_path(dir);
  const int port = 49667;
  // The gateway keeps the tool's heading (env.heading: fixed); the checkpoint learnt `follow`.
  auto gateway = start_gateway(dds_camera_config("conventions", port, path, ""), 183, (dir / "gateway.json").string());
  EmulatorThread emulator(emulator_for(port), 60000);
  std::string err;
  EXPECT_EQ(run_to_end("vpf-eval",
                       {"--policy", checkpoint(), "--drive-env", "0", "--domain", "183", "--path", path, "--runs", "1",
                        "--quiet"},
                       &err, nullptr, std::chrono::seconds(60)),
            1);
  EXPECT_NE(err.find(checkpoint()), std::string::npos) << err;
  EXPECT_NE(err.find("heading follow (policy) vs fixed (env)"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;

  // Another client that skips the check: the gateway refuses the reset and says why.
  {
    Participant participant(test_dds(183));
    Writer<msg::EnvCommand> commands(participant);
    Reader<msg::EnvInfo> infos(participant);
    ASSERT_TRUE(commands.wait_for_readers(1, std::chrono::seconds(10)));
    msg::EnvCommand reset;
    reset.env_id(0);
    reset.kind(msg::COMMAND_RESET);
    reset.direction(1);
    reset.mode(msg::MODE_EVAL);
    reset.policy_conventions("heading=follow;camera_footprint_m=0.096;image_px=64x64;control_step_s=0.032");
    commands.write(reset);
    std::string refused;
    for (int i = 0; i < 100 && refused.empty(); ++i)
      infos.take_each([&](const Sample<msg::EnvInfo>& s) { refused = s.data.refused(); },
                      std::chrono::milliseconds(50));
    EXPECT_NE(refused.find("heading follow (policy) vs fixed (env)"), std::string::npos) << refused;
  }
  gateway->signal(SIGTERM);
  EXPECT_EQ(gateway->wait(std::chrono::seconds(10)), 0) << gateway->stderr_text();
  emulator.stop();
  emulator.join();
  EXPECT_NE(gateway->stderr_text().find("reset refused"), std::string::npos) << gateway->stderr_text();
  const std::string summary = read_text(dir / "gateway.json");
  EXPECT_EQ(summary_value(summary, "episodes"), 0) << summary;

  // Eval's own sim under other conventions is refused the same way.
  EXPECT_EQ(run_to_end("vpf-eval",
                       {"--policy", checkpoint(), "--path", path, "--runs", "1", "--camera-footprint", "0.12",
                        "--quiet", "--domain", "180"},
                       &err, nullptr, std::chrono::seconds(60)),
            1);
  EXPECT_NE(err.find("camera footprint 96 mm (policy) vs 120 mm (env)"), std::string::npos) << err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vpf::testing
