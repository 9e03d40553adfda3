// The real gateway process between the RSI controller emulator (UDP) and a trainer (DDS):
// actions move the TCP by what they ask and never faster than the limits; the workspace
// box, the watchdog and shutdown bring it to rest; malformed datagrams are dropped and
// counted while valid cycles keep being answered; an idle gateway drains other envs'
// actions so the trainer's writer never blocks; env.heading follow turns the tool toward each
// step as vpf sim turns its camera; env.motion settle waits for the arm at every step and stream
// does not. DDS domains 150-155, 157, 158, 203.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <cstdlib>

#include "tests/integration/gateway_test_support.h"

namespace vpf::testing {
namespace {

constexpr double kCycleS = 0.004;

std::string camera_section() { return "camera:\n  source: " + write_camera_image() + "\n  fps: 100\n"; }

// Resets, then answers `steps` observations with the same action; returns the observations.
std::vector<Sample<msg::Observation>> drive(EnvDriver& driver, int steps, double dx_m, double dy_m,
                                            msg::ActionFrame frame = msg::FRAME_WORKBENCH) {
  std::vector<Sample<msg::Observation>> seen;
  driver.reset();
  for (int i = 0; i < steps; ++i) {
    Sample<msg::Observation> obs;
    if (!driver.next_observation(obs, std::chrono::seconds(5))) {
      ADD_FAILURE() << "no observation for step " << i;
      break;
    }
    seen.push_back(obs);
    driver.act(obs.data.key(), dx_m, dy_m, frame);
  }
  return seen;
}

TEST(GatewayMotion, ActionsMoveTheTcpByWhatTheyAskWithinTheSpeedLimit) {
  const int port = 49650;
  const std::string summary = gateway_temp_file("motion.json");
  auto gateway = start_gateway(write_gateway_config("motion", port, camera_section()), 150, summary);
  EmulatorThread emulator(emulator_for(port), 2000);  // 8 s
  Participant trainer(test_dds(150));
  EnvDriver driver(trainer);
  Reader<msg::RobotState> robot_states(trainer);
  ASSERT_TRUE(driver.wait_for_gateway(std::chrono::seconds(10)));
  // Ten steps of 15 mm along +x, the paper's step size.
  const auto observations = drive(driver, 10, 0.015, 0.0);
  Sample<msg::Observation> last;
  ASSERT_TRUE(driver.next_observation(last, std::chrono::seconds(5)));  // after the 10th step
  // The picture is the camera image, shrunk to 64x64: gray with a red stripe in the middle.
  const auto& px = last.data.pixels();
  EXPECT_NEAR(px[(32 * 64 + 2) * 3 + 0], 0x8C, 3);
  EXPECT_GT(px[(32 * 64 + 32) * 3 + 0], px[(32 * 64 + 32) * 3 + 2] + 40);  // red, not gray
  emulator.stop();
  const gateway::EmulatorStats stats = emulator.join();
  // A late reply's correction is never applied (RSI), and each carries at most 1 mm; an
  // observation is taken once the TCP is within settle_distance (0.5 mm) of its goal.
  const double tolerance_mm = 0.6 + 1.0 * static_cast<double>(stats.late);
  ASSERT_EQ(observations.size(), 10u);
  for (size_t i = 0; i < observations.size(); ++i) {
    EXPECT_EQ(observations[i].data.key().step(), i);
    // The picture's pose is the RSI pose in metres: 15 mm further each step.
    EXPECT_NEAR(observations[i].data.tcp().x_m(), 0.500 + 0.015 * i, tolerance_mm * 1e-3) << "step " << i;
    EXPECT_NEAR(observations[i].data.tcp().y_m(), 0.0, 1e-6);
    EXPECT_NEAR(observations[i].data.tcp().z_m(), 0.800, 1e-6);  // z held
  }
  EXPECT_NEAR(emulator.tcp().x_mm, 650.0, tolerance_mm);
  EXPECT_NEAR(emulator.tcp().y_mm, 0.0, 1e-6);
  EXPECT_EQ(emulator.tcp().z_mm, 800.0);
  EXPECT_LE(stats.max_abs_correction_mm, 0.25 * kCycleS * 1e3 + 1e-9);  // 0.25 m/s default
  EXPECT_EQ(stats.wrong_ipoc, 0u);
  // vpf/robot_state carries the pose RSI reports. This reader never took a sample while
  // the robot moved, so it holds the oldest ones: the stream waited for it, the episode did not.
  std::vector<Sample<msg::RobotState>> states;
  collect(
      robot_states, states, [] { return false; }, std::chrono::milliseconds(500));
  ASSERT_GT(states.size(), 100u);
  for (size_t i = 1; i < states.size(); ++i) {
    EXPECT_GE(states[i].data.tcp().x_m(), states[i - 1].data.tcp().x_m() - 1e-9);
    // RSI datagrams carry mm to 4 decimals: the reported pose rounds the arm's by up to 5e-5 mm.
    // (The bound was 1e-6 while the emulator's TCP moved by whole corrections; its lagging arm
    // now ends between decimals: 649.0200 reported for 649.01996.)
    EXPECT_LE(states[i].data.tcp().x_m() * 1e3, emulator.tcp().x_mm + 1e-4);
  }
  EXPECT_NEAR(states.front().data.tcp().x_m(), 0.5, 1e-6);
  gateway->signal(SIGTERM);
  EXPECT_EQ(gateway->wait(std::chrono::seconds(10)), 0) << gateway->stderr_text();
  EXPECT_EQ(summary_value(read_text(summary), "steps"), 10);
}

TEST(GatewayMotion, CameraFrameActionsAreTurnedByTheToolAngle) {
  const int port = 49651;
  auto gateway = start_gateway(write_gateway_config("camera_frame", port, camera_section()), 151,
                               gateway_temp_file("camera_frame.json"));
  gateway::EmulatorConfig ec = emulator_for(port);
  ec.start_tcp.a_deg = 90;  // image up = +y
  EmulatorThread emulator(ec, 1500);
  Participant trainer(test_dds(151));
  EnvDriver driver(trainer);
  ASSERT_TRUE(driver.wait_for_gateway(std::chrono::seconds(10)));
  drive(driver, 2, 0.0, 0.02, msg::FRAME_CAMERA);  // 2 x 20 mm "forward"
  Sample<msg::Observation> after;
  ASSERT_TRUE(driver.next_observation(after, std::chrono::seconds(5)));
  emulator.stop();
  const gateway::EmulatorStats stats = emulator.join();
  // Turned by A = 90: along +y, not +x. A late reply's correction is never applied (RSI), and
  // each carries at most 1 mm (0.25 m/s x 4 ms): a loaded machine leaves the TCP that much short.
  const double tolerance_mm = 1.5 + 1.0 * static_cast<double>(stats.late);
  EXPECT_NEAR(emulator.tcp().x_mm, 500.0, tolerance_mm) << stats.late << " late cycle(s)";
  EXPECT_NEAR(emulator.tcp().y_mm, 40.0, tolerance_mm) << stats.late << " late cycle(s)";
}

TEST(GatewayMotion, FollowHeadingTurnsTheToolTowardEachStepLikeTheSim) {
  const int port = 49658;
  auto gateway = start_gateway(write_gateway_config("follow", port, camera_section() + "env:\n  heading: follow\n"),
                               157, gateway_temp_file("follow.json"));
  gateway::EmulatorConfig ec = emulator_for(port);  // A = 0: image up = +x
  EmulatorThread emulator(ec, 2500);
  Participant trainer(test_dds(157));
  EnvDriver driver(trainer);
  ASSERT_TRUE(driver.wait_for_gateway(std::chrono::seconds(10)));
  // "Forward and to the right" in the camera frame: 45 degrees right of where the camera looks.
  // vpf sim turns at most 4 rad/s x 32 ms = 7.33 degrees per step toward it; so does the gateway.
  const std::vector<Sample<msg::Observation>> seen = drive(driver, 3, 0.01, 0.01, msg::FRAME_CAMERA);
  Sample<msg::Observation> after;
  ASSERT_TRUE(driver.next_observation(after, std::chrono::seconds(5)));
  emulator.stop();
  const gateway::EmulatorStats stats = emulator.join();
  ASSERT_EQ(seen.size(), 3u);
  const double per_step_deg = 4.0 * 0.032 * 180 / M_PI;
  // The gateway turns in RSI cycles, at most 4 rad/s x 4 ms = 0.92 degrees a cycle. A late
  // reply's correction is never applied (RSI), and a step settles on the gateway's commanded
  // angle, so each late cycle can leave the tool up to one cycle's turn short (CI under
  // ctest -j2 saw 1.7 degrees after 3 steps). Half a degree plus that still tells "turns at
  // the sim's limit" (7.33 per step) from not turning or turning straight to the 45 asked.
  const double per_cycle_deg = 4.0 * kCycleS * 180 / M_PI;
  const double turn_tolerance_deg = 0.5 + per_cycle_deg * static_cast<double>(stats.late);
  for (size_t i = 0; i < seen.size(); ++i)
    EXPECT_NEAR(seen[i].data.tcp().yaw_rad() * 180 / M_PI, -per_step_deg * i, turn_tolerance_deg)
        << "observation " << i;
  EXPECT_NEAR(after.data.tcp().yaw_rad() * 180 / M_PI, -3 * per_step_deg, turn_tolerance_deg);
  EXPECT_NEAR(emulator.tcp().a_deg, -3 * per_step_deg, turn_tolerance_deg) << stats.late << " late cycle(s)";
  // Each step went 45 degrees right of the camera's view at that step: y fell every time.
  EXPECT_LT(emulator.tcp().y_mm, -3 * 14.1 * std::sin(37.0 * M_PI / 180));
}

// The emulator's arm lags (12 ms servo, corrections 2 cycles late). settle: every
// observation shows the TCP at its step's goal (within settle_distance). stream: steps of
// 32 ms chain onto each other while the arm moves, so observations show it between goals,
// and the run ends where the actions add up to once the arm comes to rest.
TEST(GatewayMotion, SettleWaitsForTheArmAtEveryStepAndStreamDoesNot) {
  for (const std::string motion : {"settle", "stream"}) {
    SCOPED_TRACE(motion);
    const int port = motion == "settle" ? 49662 : 49663;
    auto gateway = start_gateway(
        write_gateway_config("motion_" + motion, port, camera_section() + "env:\n  motion: " + motion + "\n"), 203,
        gateway_temp_file("motion_" + motion + ".json"));
    EmulatorThread emulator(emulator_for(port), 3000);
    Participant trainer(test_dds(203));
    EnvDriver driver(trainer);
    ASSERT_TRUE(driver.wait_for_gateway(std::chrono::seconds(10)));
    const std::vector<Sample<msg::Observation>> seen = drive(driver, 12, 0.006, 0.0);  // 12 x 6 mm along +x
    ASSERT_EQ(seen.size(), 12u);
    Sample<msg::Observation> last;
    ASSERT_TRUE(driver.next_observation(last, std::chrono::seconds(5)));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // stream: the arm comes to rest
    emulator.stop();
    const gateway::EmulatorStats stats = emulator.join();
    gateway->signal(SIGTERM);
    EXPECT_EQ(gateway->wait(std::chrono::seconds(10)), 0) << gateway->stderr_text();
    // Observation i shows the TCP after i steps: settle puts it at x0 + 6 i mm, stream short of it.
    const double x0_mm = seen[0].data.tcp().x_m() * 1e3;
    int short_of_goal = 0;
    for (size_t i = 1; i < seen.size(); ++i) {
      const double behind_mm = x0_mm + 6.0 * static_cast<double>(i) - seen[i].data.tcp().x_m() * 1e3;
      if (motion == "settle") {
        EXPECT_NEAR(behind_mm, 0.0, 0.6 + 1.0 * static_cast<double>(stats.late)) << "step " << i;
      }
      if (behind_mm > 1.0) ++short_of_goal;
    }
    if (motion == "stream") {
      EXPECT_GE(short_of_goal, 6) << "a streaming arm is seen on its way, not at each goal";
    }
    // Either way the steps add up: 72 mm (each late cycle may cost up to 1 mm).
    EXPECT_NEAR(emulator.tcp().x_mm - x0_mm, 72.0, 0.6 + 1.0 * static_cast<double>(stats.late)) << stats.late;
  }
}

TEST(GatewayMotion, WorkspaceBoxStopsTheTcpAtItsWall) {
  const int port = 49652;
  auto gateway = start_gateway(
      write_gateway_config("box", port,
                           camera_section() + "limits:\n  workspace_mm:\n    x: [400, 540]\n    y: [-100, 100]\n"),
      152, gateway_temp_file("box.json"));
  EmulatorThread emulator(emulator_for(port), 2500);
  Participant trainer(test_dds(152));
  EnvDriver driver(trainer);
  ASSERT_TRUE(driver.wait_for_gateway(std::chrono::seconds(10)));
  drive(driver, 4, 0.03, 0.0);  // 120 mm asked, 40 mm allowed
  Sample<msg::Observation> after;
  ASSERT_TRUE(driver.next_observation(after, std::chrono::seconds(5)));
  emulator.stop();
  emulator.join();
  // RSI datagrams carry mm to 4 decimals; the bound was 1e-6 while the emulator's TCP moved by
  // whole corrections, and its lagging arm now stops between decimals (as in the first case).
  EXPECT_LE(emulator.tcp().x_mm, 540.0 + 1e-4);
  EXPECT_GT(emulator.tcp().x_mm, 539.0);
}

TEST(GatewayMotion, WatchdogBringsTheTcpToRestWhenActionsStop) {
  const int port = 49653;
  auto gateway =
      start_gateway(write_gateway_config("watchdog", port,
                                         camera_section() + "limits:\n  watchdog_s: 0.2\nenv:\n  step_timeout_s: 30\n"),
                    153, gateway_temp_file("watchdog.json"));
  EmulatorThread emulator(emulator_for(port), 100000);
  Participant trainer(test_dds(153));
  EnvDriver driver(trainer);
  ASSERT_TRUE(driver.wait_for_gateway(std::chrono::seconds(10)));
  drive(driver, 1, 0.5, 0.0);  // half a metre: 2 s at 0.25 m/s, far beyond the watchdog
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const double x1 = emulator.tcp().x_mm;
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const double x2 = emulator.tcp().x_mm;
  emulator.stop();
  const gateway::EmulatorStats stats = emulator.join();
  // 0.2 s of motion (accelerate at 2 m/s^2, cruise) plus braking: about 50 mm, not 500.
  EXPECT_GT(x1 - 500.0, 10.0);
  EXPECT_LT(x1 - 500.0, 100.0);
  EXPECT_EQ(x1, x2) << "still moving after the watchdog";
  EXPECT_LE(stats.max_abs_correction_mm, 0.25 * kCycleS * 1e3 + 1e-9);
}

TEST(GatewayMotion, ShutdownBringsTheTcpToRestBeforeExiting) {
  const int port = 49654;
  const std::string summary = gateway_temp_file("shutdown.json");
  auto gateway = start_gateway(
      write_gateway_config(
          "shutdown", port,
          camera_section() + "limits:\n  watchdog_s: 5\n  max_accel_m_s2: 1.0\nenv:\n  step_timeout_s: 30\n"),
      154, summary);
  gateway::EmulatorConfig ec = emulator_for(port);
  ec.timeout_cycles = 25;  // after the gateway exits the emulator stops like RSI does
  EmulatorThread emulator(ec, 100000);
  Participant trainer(test_dds(154));
  EnvDriver driver(trainer);
  ASSERT_TRUE(driver.wait_for_gateway(std::chrono::seconds(10)));
  drive(driver, 1, 0.5, 0.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(600));  // at full speed by now
  gateway->signal(SIGTERM);
  EXPECT_EQ(gateway->wait(std::chrono::seconds(10)), 0) << gateway->stderr_text();
  const gateway::EmulatorStats stats = emulator.join();
  EXPECT_TRUE(stats.stopped_by_timeout);  // the gateway stopped answering once at rest
  EXPECT_EQ(summary_value(read_text(summary), "at_rest"), 1);
  // Braking from 0.25 m/s at 1 m/s^2 per axis / sqrt(2) takes ~0.35 s; the TCP stopped short.
  EXPECT_LT(emulator.tcp().x_mm - 500.0, 400.0);
  EXPECT_LE(stats.max_abs_correction_mm, 0.25 * kCycleS * 1e3 + 1e-9);
}

TEST(GatewayMotion, MalformedDatagramsAreDroppedAndCountedWhileValidCyclesAreAnswered) {
  const int port = 49655;
  const std::string summary = gateway_temp_file("fuzz.json");
  auto gateway = start_gateway(write_gateway_config("fuzz", port, camera_section()), 155, summary);
  gateway::EmulatorConfig ec = emulator_for(port);
  ec.fuzz = true;
  ec.fuzz_every = 2;  // a malformed datagram before every second valid one
  const double stolen_before_ms = stolen_cpu_ms();
  EmulatorThread emulator(ec, 100000);  // stopped once the last step has settled
  Participant trainer(test_dds(155));
  EnvDriver driver(trainer);
  ASSERT_TRUE(driver.wait_for_gateway(std::chrono::seconds(10)));
  drive(driver, 10, 0.02, -0.01);  // moving while under fire
  // Stop only after the 10th step settled: a fixed cycle count can end mid-step on a slow machine.
  Sample<msg::Observation> after;
  ASSERT_TRUE(driver.next_observation(after, std::chrono::seconds(10)));
  emulator.stop();
  const gateway::EmulatorStats stats = emulator.join();
  const double stolen_during_ms = stolen_cpu_ms() - stolen_before_ms;
  gateway->signal(SIGTERM);
  ASSERT_EQ(gateway->wait(std::chrono::seconds(10)), 0) << gateway->stderr_text();
  const std::string json = read_text(summary);
  EXPECT_GE(stats.fuzz_sent, 300u);  // 10 steps take ~1.5 s or more: >= 375 cycles, a fuzz every second
  EXPECT_NEAR(static_cast<double>(stats.fuzz_sent), static_cast<double>(stats.cycles) / 2.0, 1.0);
  EXPECT_EQ(summary_value(json, "dropped.malformed") + summary_value(json, "dropped.oversized"), stats.fuzz_sent)
      << json;
  EXPECT_EQ(summary_value(json, "answered"), stats.cycles) << json;
  // Shared CI cores may delay a few replies; time the host took from the vCPUs (steal) is not
  // the gateway's, and every 4 ms of it may cost a cycle.
  EXPECT_GE(static_cast<double>(stats.replies), 0.95 * static_cast<double>(stats.cycles) - stolen_during_ms / 4.0)
      << stolen_during_ms << " ms stolen by the host";
  EXPECT_EQ(stats.wrong_ipoc, 0u);
  EXPECT_EQ(stats.bad_replies, 0u);
  EXPECT_LE(stats.max_abs_correction_mm, 0.25 * kCycleS * 1e3 + 1e-9);
  // A late reply's correction is never applied (RSI), and each carries at most 1 mm.
  const double lost_mm = 1.0 * static_cast<double>(stats.late);
  EXPECT_NEAR(emulator.tcp().x_mm, 700.0, 0.6 + lost_mm)
      << "late " << stats.late << " stale " << stats.stale_replies << " cycles " << stats.cycles << " replies "
      << stats.replies << "\n"
      << json;
  EXPECT_NEAR(emulator.tcp().y_mm, -100.0, 0.6 + lost_mm);
}

// A robot PC gets a small binary: the gateway must not pull in the trainer's libtorch.
TEST(GatewayBuild, LinksWithoutLibtorch) {
  const std::string listing = gateway_temp_file("ldd.txt");
  ASSERT_EQ(std::system(("ldd " + std::string(VPF_BIN_DIR) + "/vpf-gateway > " + listing).c_str()), 0);
  const std::string libraries = read_text(listing);
  EXPECT_NE(libraries.find("libfastrtps"), std::string::npos) << libraries;  // the listing is real
  EXPECT_EQ(libraries.find("libtorch"), std::string::npos) << libraries;
  EXPECT_EQ(libraries.find("libc10"), std::string::npos) << libraries;
}

// Every env reads every env's actions: a gateway that took them only while awaiting its own
// filled its reader (256) and then blocked the trainer's reliable writer for every env.
TEST(GatewayMotion, ActionsForOtherEnvsNeverBlockTheTrainer) {
  const int port = 49657;
  auto gateway =
      start_gateway(write_gateway_config("drain", port, camera_section()), 158, gateway_temp_file("drain.json"));
  EmulatorThread emulator(emulator_for(port), 100000);
  Participant trainer(test_dds(158));
  EnvDriver driver(trainer);
  ASSERT_TRUE(driver.wait_for_gateway(std::chrono::seconds(10)));
  Writer<msg::Action> actions(trainer);
  ASSERT_TRUE(actions.wait_for_readers(1, std::chrono::seconds(10)));
  msg::Action a;
  a.key().env_id(7);  // not the gateway's env; the gateway is idle (no reset)
  a.frame(msg::FRAME_WORKBENCH);
  for (uint32_t step = 0; step < 1500; ++step) {
    a.key().step(step);
    bool written = false;
    ASSERT_NO_THROW(written = actions.write(a)) << "blocked at action " << step;
    ASSERT_TRUE(written);
  }
  EXPECT_TRUE(actions.wait_acknowledged(std::chrono::seconds(10)));
  drive(driver, 2, 0.01, 0.0);  // and it still serves its own env
  emulator.stop();
  emulator.join();
}

}  // namespace
}  // namespace vpf::testing
