// --realism NAME[:key=value,...]: the profile table, overrides, and one clear error per
// kind of bad input; the option itself through vpf sim's flags.
#include "sim_publisher/env/realism.h"

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pipeline/cli_args.h"
#include "pipeline/errors.h"
#include "sim_publisher/env/sim_cli.h"

namespace vpf::sim {
namespace {

std::string usage_error(const std::string& text) {
  try {
    parse_realism(text);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Realism, IdealIsTheDefaultAndIdeal) {
  EXPECT_EQ(RealismProfile{}.name, "ideal");
  EXPECT_TRUE(RealismProfile{}.is_ideal());
  EXPECT_TRUE(parse_realism("ideal").is_ideal());
  EXPECT_TRUE(parse_realism("ideal:noise_sd=4").is_ideal());  // noise alone: the plain camera has it
  EXPECT_FALSE(parse_realism("ideal:delay_s=0.01").is_ideal());
  EXPECT_FALSE(parse_realism("kr6-rsi").is_ideal());
  EXPECT_FALSE(parse_realism("harsh").is_ideal());
}

// Both KR 6 profiles come from the one cell table the gateway's defaults come from.
void expect_cell(const RealismProfile& p, const gateway::CellParameters& c) {
  EXPECT_EQ(p.motion, c.motion) << p.name;
  EXPECT_DOUBLE_EQ(p.rsi_cycle_s, c.rsi_cycle_s) << p.name;
  EXPECT_DOUBLE_EQ(p.max_speed_m_s, c.max_speed_m_s) << p.name;
  EXPECT_DOUBLE_EQ(p.max_accel_m_s2, c.max_accel_m_s2) << p.name;
  EXPECT_DOUBLE_EQ(p.max_turn_deg_s, c.max_turn_deg_s) << p.name;
  EXPECT_DOUBLE_EQ(p.max_turn_accel_deg_s2, c.max_turn_accel_deg_s2) << p.name;
  EXPECT_DOUBLE_EQ(p.servo_tau_s, c.servo_tau_s) << p.name;
  EXPECT_DOUBLE_EQ(p.correction_delay_cycles, c.correction_delay_cycles) << p.name;
  EXPECT_DOUBLE_EQ(p.settle_speed_m_s, c.settle_speed_m_s) << p.name;
  EXPECT_DOUBLE_EQ(p.settle_distance_m, c.settle_distance_m) << p.name;
  EXPECT_DOUBLE_EQ(p.settle_turn_deg, c.settle_turn_deg) << p.name;
  EXPECT_DOUBLE_EQ(p.step_timeout_s, c.step_timeout_s) << p.name;
  EXPECT_DOUBLE_EQ(p.delay_s, c.camera_latency_s) << p.name;
}

TEST(Realism, Kr6RsiIsTheShippedGatewayAndKr6RsiStreamTheSameCellStreaming) {
  const RealismProfile settle = parse_realism("kr6-rsi");
  EXPECT_EQ(settle.name, "kr6-rsi");
  expect_cell(settle, gateway::kKr6RsiSettle);
  const RealismProfile stream = parse_realism("kr6-rsi-stream");
  expect_cell(stream, gateway::kKr6RsiStream);
  // The values outside checks rely on: settle at gateway.yaml's 0.25 m/s and 2 m/s^2, stream
  // at >= 0.4 m/s, a 12 ms servo lag and RSI's 2-cycle delay in both.
  EXPECT_EQ(settle.motion, gateway::MotionMode::kSettle);
  EXPECT_DOUBLE_EQ(settle.max_speed_m_s, 0.25);
  EXPECT_DOUBLE_EQ(settle.max_accel_m_s2, 2.0);
  EXPECT_EQ(stream.motion, gateway::MotionMode::kStream);
  EXPECT_GE(stream.max_speed_m_s, 0.4);
  for (const RealismProfile& p : {settle, stream}) {
    EXPECT_DOUBLE_EQ(p.servo_tau_s, 0.012);
    EXPECT_DOUBLE_EQ(p.correction_delay_cycles, 2);
    EXPECT_DOUBLE_EQ(p.exposure_s, 0.008);  // the same camera on both
  }
}

TEST(Realism, MotionIsAWordAndAnythingElseIsOneError) {
  EXPECT_EQ(parse_realism("kr6-rsi:motion=stream").motion, gateway::MotionMode::kStream);
  EXPECT_EQ(parse_realism("kr6-rsi-stream:motion=settle").motion, gateway::MotionMode::kSettle);
  EXPECT_FALSE(parse_realism("ideal:motion=stream").is_ideal());
  const std::string e = usage_error("kr6-rsi:motion=fast");
  EXPECT_NE(e.find("--realism"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'motion' must be settle or stream, got 'fast'"), std::string::npos) << e;
  EXPECT_NE(usage_error("kr6-rsi:motion=stream,motion=settle").find("given twice"), std::string::npos);
  EXPECT_NE(usage_error("kr6-rsi:correction_delay_cycles=1.5").find("an integer in [0, 10] cycles"), std::string::npos);
  EXPECT_NE(usage_error("kr6-rsi:max_speed_m_s=3").find("[0, 2] m/s"), std::string::npos);
}

TEST(Realism, OverridesChangeOnlyTheirKeys) {
  const RealismProfile base = parse_realism("kr6-rsi");
  const RealismProfile p = parse_realism("kr6-rsi:delay_s=0.02,servo_tau_s=0.03");
  EXPECT_DOUBLE_EQ(p.delay_s, 0.02);
  EXPECT_DOUBLE_EQ(p.servo_tau_s, 0.03);
  EXPECT_DOUBLE_EQ(p.exposure_s, base.exposure_s);
  EXPECT_DOUBLE_EQ(p.mount_yaw_rad, base.mount_yaw_rad);
  EXPECT_DOUBLE_EQ(parse_realism("kr6-rsi:blur_samples=3").blur_samples, 3);
  EXPECT_DOUBLE_EQ(parse_realism("harsh:mount_x_m=-0.004").mount_x_m, -0.004);
}

TEST(Realism, UnknownProfileNamesTheProfiles) {
  const std::string e = usage_error("kr7");
  EXPECT_NE(e.find("--realism"), std::string::npos) << e;
  EXPECT_NE(e.find("'kr7'"), std::string::npos) << e;
  EXPECT_NE(e.find("ideal, kr6-rsi, kr6-rsi-stream, harsh"), std::string::npos) << e;
}

TEST(Realism, UnknownKeyNamesTheKeys) {
  const std::string e = usage_error("kr6-rsi:delay=0.1");
  EXPECT_NE(e.find("--realism"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'delay'"), std::string::npos) << e;
  EXPECT_NE(e.find("delay_s"), std::string::npos) << e;
}

TEST(Realism, BadValuesNameTheKeyAndTheRange) {
  for (const char* bad : {"abc", "-0.01", "0.3", "nan", "inf", "", "0.1x"}) {
    const std::string e = usage_error(std::string("kr6-rsi:delay_s=") + bad);
    EXPECT_NE(e.find("--realism"), std::string::npos) << e;
    EXPECT_NE(e.find("key 'delay_s' must be [0, 0.2] s"), std::string::npos) << e;
    EXPECT_NE(e.find(std::string("got '") + bad + "'"), std::string::npos) << e;
  }
  EXPECT_NE(usage_error("kr6-rsi:blur_samples=2.5").find("an integer in [1, 8] renders"), std::string::npos);
  EXPECT_NE(usage_error("kr6-rsi:mount_x_m=0.5").find("[-0.02, 0.02] m"), std::string::npos);
  EXPECT_NE(usage_error("kr6-rsi:servo_tau_s=-1").find("servo_tau_s"), std::string::npos);
}

TEST(Realism, MalformedOverrideListsAreRefused) {
  EXPECT_NE(usage_error("kr6-rsi:").find("KEY=VALUE"), std::string::npos);
  EXPECT_NE(usage_error("kr6-rsi:delay_s").find("KEY=VALUE"), std::string::npos);
  EXPECT_NE(usage_error("kr6-rsi:delay_s=0.01,").find("KEY=VALUE"), std::string::npos);
  EXPECT_NE(usage_error("kr6-rsi:delay_s=0.01,delay_s=0.02").find("given twice"), std::string::npos);
  EXPECT_NE(usage_error("").find("unknown profile ''"), std::string::npos);
}

TEST(Realism, HelpListsEveryProfileParameterUnitAndSource) {
  const std::string help = realism_help_text();
  for (const auto& preset : realism_presets())
    EXPECT_NE(help.find("profile " + preset.profile.name + ":"), std::string::npos) << preset.profile.name;
  for (const auto& p : realism_parameters()) {
    EXPECT_NE(help.find(p.key), std::string::npos) << p.key;
    EXPECT_NE(help.find(p.unit), std::string::npos) << p.key;
  }
  EXPECT_NE(help.find("KUKA.RSI manual"), std::string::npos);
  EXPECT_NE(help.find("[ours]"), std::string::npos);
  EXPECT_NE(help.find("--robot"), std::string::npos);  // the kinematic model is not a profile's
  EXPECT_NE(help.find("motion"), std::string::npos);
  EXPECT_NE(help.find("settle | stream"), std::string::npos);
  // Every parameter of a built-in KR 6 profile (and its motion) has a source of its own.
  for (const auto& preset : realism_presets()) {
    if (preset.profile.name == "ideal") continue;
    std::vector<std::string> keys = {"motion"};
    for (const auto& p : realism_parameters()) keys.push_back(p.key);
    for (const auto& key : keys) {
      bool found = false;
      for (const auto& s : preset.sources) found = found || (s.key == key && std::string(s.source).size() > 3);
      EXPECT_TRUE(found) << preset.profile.name << " " << key;
    }
  }
}

TEST(Realism, BuiltInProfilesAreInsideTheirOwnRanges) {
  for (const auto& preset : realism_presets())
    for (const auto& p : realism_parameters()) {
      const double v = preset.profile.*p.field;
      EXPECT_GE(v, p.min) << preset.profile.name << " " << p.key;
      EXPECT_LE(v, p.max) << preset.profile.name << " " << p.key;
    }
}

// The loop a corrective label closes: each step takes back K of the offset it saw d steps ago.
bool loop_settles(double gain, int dead_steps) {
  std::vector<double> x(dead_steps + 1, 1.0);  // an offset of 1, seen in every older image too
  for (int k = 0; k < 5000; ++k) x.push_back(x.back() - gain * x[x.size() - 1 - dead_steps]);
  return std::abs(x.back()) < 1e-3;
}

TEST(Realism, TheCorrectiveGainIsHalfWhatTheDeadTimeKeepsStable) {
  EXPECT_EQ(dead_time_steps(parse_realism("ideal"), 0.032), 0);
  EXPECT_EQ(dead_time_steps(parse_realism("kr6-rsi"), 0.032), 0);  // settle: the image shows the arm at rest
  EXPECT_DOUBLE_EQ(corrective_gain_for(parse_realism("kr6-rsi"), 0.032), 1.0);
  const RealismProfile stream = parse_realism("kr6-rsi-stream");
  EXPECT_EQ(dead_time_steps(stream, 0.032), 2);  // 22 ms + 2 x 4 ms + 12 ms = 42 ms
  const double gain = corrective_gain_for(stream, 0.032);
  EXPECT_NEAR(gain, std::sin(M_PI / 10), 1e-12);  // half of 0.618
  for (int d = 1; d <= 4; ++d) {
    RealismProfile p = stream;
    p.delay_s = 0.032 * d - 0.020 - 1e-4;  // 20 ms of RSI delay and lag: d steps in all
    ASSERT_EQ(dead_time_steps(p, 0.032), d);
    const double k = corrective_gain_for(p, 0.032);
    EXPECT_TRUE(loop_settles(k, d)) << d;
    EXPECT_TRUE(loop_settles(1.6 * k, d)) << d;   // inside the margin
    EXPECT_FALSE(loop_settles(2.1 * k, d)) << d;  // past the stability limit
  }
  EXPECT_FALSE(loop_settles(1.0, 2)) << "the one-step return of before oscillates off the line";
}

TEST(Realism, ARandomisedCellStaysInItsRangesAndRepeatsPerDraw) {
  const RealismProfile base = parse_realism("kr6-rsi");
  std::mt19937 a(7), b(7), c(8);
  const RealismProfile one = randomised_cell(base, 0.3, a), same = randomised_cell(base, 0.3, b),
                       other = randomised_cell(base, 0.3, c);
  EXPECT_DOUBLE_EQ(one.servo_tau_s, same.servo_tau_s);
  EXPECT_NE(one.servo_tau_s, other.servo_tau_s);
  for (const RealismProfile& r : {one, other}) {
    EXPECT_GE(r.servo_tau_s, 0.7 * base.servo_tau_s);
    EXPECT_LE(r.servo_tau_s, 1.3 * base.servo_tau_s);
    EXPECT_GE(r.delay_s, 0.7 * base.delay_s);
    EXPECT_LE(r.max_accel_m_s2, 1.3 * base.max_accel_m_s2);
    EXPECT_DOUBLE_EQ(r.max_speed_m_s, base.max_speed_m_s);  // only the three
  }
}

SimConfig config_from(std::vector<const char*> argv) {
  argv.insert(argv.begin(), "vpf sim");
  CliArgs args("vpf sim", "test");
  add_sim_options(args);
  EXPECT_TRUE(args.parse(static_cast<int>(argv.size()), argv.data()));
  return sim_config_from(args);
}

TEST(RealismCli, ProfileSetsNoiseUnlessNoiseIsGiven) {
  EXPECT_EQ(config_from({}).realism.name, "ideal");
  EXPECT_DOUBLE_EQ(config_from({}).camera.noise_sd, 0.0);
  const SimConfig kr6 = config_from({"--realism", "kr6-rsi:delay_s=0.02"});
  EXPECT_DOUBLE_EQ(kr6.realism.delay_s, 0.02);
  EXPECT_DOUBLE_EQ(kr6.camera.noise_sd, 2.0);
  const SimConfig quiet = config_from({"--realism", "kr6-rsi", "--noise", "0"});
  EXPECT_DOUBLE_EQ(quiet.camera.noise_sd, 0.0);
  EXPECT_DOUBLE_EQ(quiet.realism.noise_sd, 0.0);  // the banner shows what is used
  EXPECT_NE(describe(kr6).find("realism kr6-rsi: motion=settle rsi_cycle_s=0.004"), std::string::npos) << describe(kr6);
  EXPECT_NE(describe(kr6).find("delay_s=0.02 "), std::string::npos);
  EXPECT_NE(describe(config_from({})).find("realism ideal"), std::string::npos);
}

TEST(RealismCli, CorrectiveGainAndCellRandomisationAreChecked) {
  EXPECT_LT(config_from({}).corrective_gain, 0) << "auto";
  EXPECT_DOUBLE_EQ(config_from({"--corrective-gain", "0.5"}).corrective_gain, 0.5);
  EXPECT_THROW(config_from({"--corrective-gain", "1.5"}), UsageError);
  EXPECT_THROW(config_from({"--corrective-gain", "0"}), UsageError);
  EXPECT_DOUBLE_EQ(config_from({"--realism", "kr6-rsi", "--randomise-cell", "0.3"}).randomise_cell, 0.3);
  EXPECT_THROW(config_from({"--randomise-cell", "0.3"}), UsageError) << "the ideal cell has nothing to randomise";
  EXPECT_THROW(config_from({"--realism", "kr6-rsi", "--randomise-cell", "2"}), UsageError);
}

TEST(RealismCli, BadProfileIsOneUsageError) {
  EXPECT_THROW(config_from({"--realism", "kr6-rsi:delay_s=-1"}), UsageError);
  EXPECT_THROW(config_from({"--realism", "ideal2"}), UsageError);
}

TEST(RealismCliDeathTest, HelpPrintsTheTableAndExitsZero) {
  EXPECT_EXIT(config_from({"--realism", "help"}), ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace vpf::sim
