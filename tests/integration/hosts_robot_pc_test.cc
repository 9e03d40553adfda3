// Faults on other hosts (tests/integration/emulated_hosts.h) for the two processes that
// guard what cannot be redone: the robot PC and the recorder.
// - The robot PC (a gateway and the RSI controller emulator on one host) loses its network
//   while the arm carries out a trainer's long move from another host: the watchdog brakes
//   the arm, the RSI cycle is answered throughout, and after the heal the same trainer
//   resets and steps again.
// - A recorder on another host than the sim is killed (SIGKILL): `vpf bag recover` turns its
//   cut file into a valid one holding every message up to the last flush, with no hole.
// Root (skipped elsewhere). DDS domains: 210 (robot PC), 211 (recorder).
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <regex>
#include <thread>

#include "pipeline/clock.h"
#include "tests/integration/emulated_hosts.h"
#include "tests/integration/gateway_test_support.h"
#include "tests/integration/recording_test_support.h"

namespace vpf::testing {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

// The first number after `label` in `text` (NaN when absent).
double number_after(const std::string& text, const std::string& label) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(label + " ?(-?[0-9.]+)"))) return std::nan("");
  return std::stod(m[1]);
}

TEST(RobotPcAcrossHosts, ALostNetworkBrakesTheArmAndTheTrainerDrivesAgainAfterTheHeal) {
  if (const std::string why = EmulatedHosts::unavailable_reason(); !why.empty()) GTEST_SKIP() << why;
  EmulatedHosts hosts(2);  // 0: the robot PC, 1: the trainer's machine
  const int port = 49670;  // on the robot PC's own loopback
  const std::string summary = gateway_temp_file("hosts_robot_pc.json");
  const std::string config =
      write_gateway_config("hosts_robot_pc", port,
                           "camera:\n  source: " + write_camera_image() +
                               "\n  fps: 100\nlimits:\n  watchdog_s: 0.2\nenv:\n  step_timeout_s: 60\n");
  auto gateway =
      hosts.start(0, "vpf-gateway", {"--config", config, "--domain", "210", "--quiet", "--summary-json", summary});
  ASSERT_TRUE(gateway->wait_for_stderr(kRsiOpen, seconds(5))) << gateway->stderr_text();
  auto controller = hosts.start(
      0, "vpf-rsi-emulator",
      {"--port", std::to_string(port), "--start", "500,0,800,0,90,0", "--seconds", "120", "--timeout-cycles", "100"});
  // Half a metre: 2 s at the default 0.25 m/s, ten times what the 0.2 s watchdog allows.
  auto trainer = hosts.start(1, VPF_TEST_ENV_DRIVER, {"--domain", "210", "--dx-m", "0.5", "--hold-s", "12"});
  ASSERT_TRUE(trainer->wait_for_stdout("action sent", seconds(60))) << trainer->stderr_text() << gateway->stderr_text();
  hosts.set_link_up(0, false);  // the robot PC's network cable, while the arm moves
  std::this_thread::sleep_for(seconds(10));
  EXPECT_TRUE(controller->running()) << "the RSI cycle stopped during the partition: " << controller->stdout_text();
  hosts.set_link_up(0, true);

  ASSERT_EQ(trainer->wait(seconds(90)), 0) << trainer->stderr_text() << gateway->stderr_text();
  const double start_x_m = number_after(trainer->stdout_text(), "from x_m");
  const double rest_x_m = number_after(trainer->stdout_text(), "at x_m");
  EXPECT_NEAR(start_x_m, 0.500, 1e-3);
  // 0.2 s of motion (accelerating at 2 m/s^2, then cruising) and braking: tens of mm, not 500.
  EXPECT_GT(rest_x_m - start_x_m, 0.010) << trainer->stdout_text();
  EXPECT_LT(rest_x_m - start_x_m, 0.100) << trainer->stdout_text();
  EXPECT_TRUE(controller->running()) << controller->stdout_text();
  gateway->signal(SIGTERM);
  ASSERT_EQ(gateway->wait(seconds(15)), 0) << gateway->stderr_text();
  EXPECT_EQ(controller->wait(seconds(15)), 0) << controller->stdout_text();  // its RSI timeout stop
  // The arm is where the trainer saw it after the heal: it never moved again.
  EXPECT_NEAR(number_after(controller->stdout_text(), "TCP now X") * 1e-3, rest_x_m, 0.5e-3)
      << controller->stdout_text();
  EXPECT_NE(controller->stdout_text().find(" 0 wrong IPOC"), std::string::npos) << controller->stdout_text();
  const std::string json = read_text(summary);
  EXPECT_GE(summary_value(json, "watchdog_stops"), 1) << json;
  EXPECT_EQ(summary_value(json, "at_rest"), 1) << json;
  EXPECT_EQ(summary_value(json, "episodes"), 2) << json;
}

TEST(RecorderAcrossHosts, AKilledRemoteRecorderIsRecoveredUpToTheLastFlush) {
  if (const std::string why = EmulatedHosts::unavailable_reason(); !why.empty()) GTEST_SKIP() << why;
  EmulatedHosts hosts(2);  // 0: the sim, 1: the recorder
  const std::string cut = temp_file("hosts_killed.mcap"), fixed = temp_file("hosts_recovered.mcap");
  auto recorder = hosts.start(1, "vpf-record", {"-o", cut, "--domain", "211", "--flush-interval", "0.5", "--quiet"});
  // Unpaced, for longer than the recorder lives; from the first observation, once it is matched.
  auto sim = hosts.start(
      0, "vpf-sim", {"--path", "train", "--episodes", "200", "--wait-subscribers", "1", "--domain", "211", "--quiet"});
  std::this_thread::sleep_for(seconds(6));
  const uint64_t killed_at_ns = static_cast<uint64_t>(wall_clock_ns());
  recorder->signal(SIGKILL);
  recorder->wait(seconds(10));
  sim->signal(SIGINT);
  sim->wait(seconds(30));

  std::string err;
  ASSERT_EQ(hosts.run(1, "vpf-bag", {"recover", cut, fixed}, &err), 0) << err;
  expect_recovered_up_to_the_kill(fixed, killed_at_ns);
  fs::remove(cut);
  fs::remove(fixed);
}

}  // namespace
}  // namespace vpf::testing
