// The check that the simulation predicts the robot: the same actions through `vpf sim --mode
// env --realism kr6-rsi` and through `vpf gateway` (env.motion settle) + the RSI controller
// emulator, with the same servo lag and RSI delay, move the TCP along the same track: within
// 0.5 mm at every step in settle mode (plus what late RSI replies cost, each at most a
// cycle's 1 mm). Streaming (kr6-rsi-stream against gateway_stream.yaml's limits) a robot
// step also lasts the DDS round trip and the gateway's polling longer than the sim's 32 ms
// (a few ms: ~1 mm at 0.33 m/s), which the test bounds at 3 mm and prints.
// DDS domains 204 (the sim) and 206 (the gateway); RSI port 49668.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <fstream>
#include <vector>

#include <Eigen/Core>

#include "robot_gateway/rsi/kr6_cell.h"
#include "tests/integration/gateway_test_support.h"

namespace vpf::testing {
namespace {

constexpr uint32_t kSimDomain = 204, kGatewayDomain = 206;
constexpr int kRsiPort = 49668;
constexpr int kSteps = 24;

// Workbench-frame actions, metres: 6-15 mm forward with sideways wiggles and a zero step.
std::vector<Eigen::Vector2d> scripted_actions() {
  std::vector<Eigen::Vector2d> actions;
  for (int i = 0; i < kSteps; ++i)
    actions.push_back(i == 5 ? Eigen::Vector2d::Zero()
                             : Eigen::Vector2d(0.0105 + 0.0045 * std::sin(i), 0.004 * std::cos(1.3 * i)));
  return actions;
}

// A straight path along +x from the workbench origin (the sim needs one; the gateway scores on
// it and, with env.move_to_start, finds its TCP already at its start).
std::string write_line_path() {
  const std::string file = gateway_temp_file("parity_line.csv");
  std::ofstream out(file);
  out << "x_m,y_m\n";
  for (int i = 0; i <= 40; ++i) out << 0.01 * i << ",0\n";
  return file;
}

// Resets env 0, answers each observation with the next action and returns the TCP after
// every step (workbench frame), relative to the first observation's.
std::vector<Eigen::Vector2d> drive_track(EnvDriver& driver) {
  std::vector<Eigen::Vector2d> track;
  driver.reset();
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  const std::vector<Eigen::Vector2d> actions = scripted_actions();
  for (int i = 0; i < kSteps; ++i) {
    Sample<msg::Observation> obs;
    if (!driver.next_observation(obs, std::chrono::seconds(10))) {
      ADD_FAILURE() << "no observation for step " << i;
      break;
    }
    if (i == 0) start = {obs.data.tcp().x_m(), obs.data.tcp().y_m()};
    driver.act(obs.data.key(), actions[i].x(), actions[i].y());
    Sample<msg::StepResult> result;
    bool got = false;
    while (!got && driver.next_result(result, std::chrono::seconds(10)))
      got = result.data.key().step() == obs.data.key().step();
    if (!got) {
      ADD_FAILURE() << "no step result for step " << i;
      break;
    }
    track.push_back(Eigen::Vector2d(result.data.tcp().x_m(), result.data.tcp().y_m()) - start);
  }
  driver.close();
  return track;
}

std::vector<Eigen::Vector2d> sim_track(const std::string& realism, const std::string& path) {
  ChildProcess sim("vpf-sim", {"--mode", "env", "--env-id", "0", "--path", path, "--heading", "fixed", "--realism",
                               realism, "--domain", domain_arg(kSimDomain), "--quiet"});
  Participant trainer(test_dds(kSimDomain));
  EnvDriver driver(trainer);
  EXPECT_TRUE(driver.wait_for_gateway(std::chrono::seconds(20))) << sim.stderr_text();
  std::vector<Eigen::Vector2d> track = drive_track(driver);
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(std::chrono::seconds(10)), 0) << sim.stderr_text();
  return track;
}

struct RobotRun {
  std::vector<Eigen::Vector2d> track;
  std::uint64_t late_cycles = 0;
};

RobotRun robot_track(const std::string& config_yaml, const std::string& name) {
  auto gateway = start_gateway(write_gateway_config(name, kRsiPort, config_yaml), kGatewayDomain,
                               gateway_temp_file(name + ".json"));
  gateway::EmulatorConfig emulator_config = emulator_for(kRsiPort);  // the KR 6 cell's arm (kr6_cell.h)
  EXPECT_DOUBLE_EQ(emulator_config.servo_tau_s, gateway::kKr6RsiSettle.servo_tau_s);
  EXPECT_EQ(emulator_config.correction_delay_cycles, gateway::kKr6RsiSettle.correction_delay_cycles);
  EmulatorThread emulator(emulator_config, 10000);
  Participant trainer(test_dds(kGatewayDomain));
  EnvDriver driver(trainer);
  EXPECT_TRUE(driver.wait_for_gateway(std::chrono::seconds(10)));
  RobotRun run;
  run.track = drive_track(driver);
  emulator.stop();
  run.late_cycles = emulator.join().late;
  gateway->signal(SIGTERM);
  EXPECT_EQ(gateway->wait(std::chrono::seconds(10)), 0) << gateway->stderr_text();
  return run;
}

// The gateway section for a mode: the shipped config's limits (gateway.yaml or
// gateway_stream.yaml), a picture for a camera, the path and the workbench at the start TCP.
std::string gateway_yaml(const gateway::CellParameters& cell, const std::string& path) {
  char limits[400];
  std::snprintf(limits, sizeof limits,
                "limits:\n  max_speed_m_s: %g\n  max_accel_m_s2: %g\n  max_turn_deg_s: %g\n"
                "  max_turn_accel_deg_s2: %g\n",
                cell.max_speed_m_s, cell.max_accel_m_s2, cell.max_turn_deg_s, cell.max_turn_accel_deg_s2);
  // heading fixed: vpf sim's fixed view has image up = workbench +y, the emulator starts at A 0.
  return std::string(limits) + "camera:\n  source: " + write_camera_image() +
         "\n  fps: 100\n  yaw_offset_deg: 90\nenv:\n  motion: " + std::string(gateway::motion_mode_name(cell.motion)) +
         "\n  path: " + path + "\n  workbench_origin_mm: [500, 0]\n";
}

double max_gap_mm(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double gap = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) gap = std::max(gap, (a[i] - b[i]).norm() * 1e3);
  return gap;
}

TEST(GatewayParity, SettlingTheSimAndTheRobotLoopMoveTheTcpAlongTheSameTrack) {
  const std::string path = write_line_path();
  const std::vector<Eigen::Vector2d> sim = sim_track("kr6-rsi:noise_sd=0", path);
  const RobotRun robot = robot_track(gateway_yaml(gateway::kKr6RsiSettle, path), "parity_settle");
  ASSERT_EQ(sim.size(), static_cast<size_t>(kSteps));
  ASSERT_EQ(robot.track.size(), static_cast<size_t>(kSteps));
  const double allowed_mm = 0.5 + 1.0 * static_cast<double>(robot.late_cycles);
  for (int i = 0; i < kSteps; ++i)
    EXPECT_LE((sim[i] - robot.track[i]).norm() * 1e3, allowed_mm)
        << "step " << i << ": sim (" << sim[i].x() * 1e3 << ", " << sim[i].y() * 1e3 << ") mm, robot ("
        << robot.track[i].x() * 1e3 << ", " << robot.track[i].y() * 1e3 << ") mm; late cycles " << robot.late_cycles;
  std::printf(
      "settle: largest gap between the sim's and the robot loop's TCP after a step %.3f mm (%d steps, "
      "%llu late cycles)\n",
      max_gap_mm(sim, robot.track), kSteps, static_cast<unsigned long long>(robot.late_cycles));
}

TEST(GatewayParity, StreamingTheTracksDifferOnlyByTheRobotLoopsStepTiming) {
  const std::string path = write_line_path();
  const std::vector<Eigen::Vector2d> sim = sim_track("kr6-rsi-stream:noise_sd=0", path);
  const RobotRun robot = robot_track(gateway_yaml(gateway::kKr6RsiStream, path), "parity_stream");
  ASSERT_EQ(sim.size(), static_cast<size_t>(kSteps));
  ASSERT_EQ(robot.track.size(), static_cast<size_t>(kSteps));
  const double gap_mm = max_gap_mm(sim, robot.track);
  for (int i = 0; i < kSteps; ++i)
    std::printf("step %2d: sim %7.2f %6.2f  robot %7.2f %6.2f mm\n", i, sim[i].x() * 1e3, sim[i].y() * 1e3,
                robot.track[i].x() * 1e3, robot.track[i].y() * 1e3);
  std::printf(
      "stream: largest gap between the sim's and the robot loop's TCP after a step %.3f mm (%d steps, "
      "%llu late cycles)\n",
      gap_mm, kSteps, static_cast<unsigned long long>(robot.late_cycles));
  // A few ms of step timing, never a step (~10 mm): a gateway that waited for a frame after
  // each step's end ran 10 mm ahead.
  EXPECT_LE(gap_mm, 3.0 + 1.0 * static_cast<double>(robot.late_cycles));
}

}  // namespace
}  // namespace vpf::testing
