// --realism NAME[:key=value,...]: the profile table, overrides, and one clear error per
// kind of bad input; the option itself through vpf sim's flags.
#include "sim_publisher/env/realism.h"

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

TEST(Realism, Kr6RsiValues) {
  const RealismProfile p = parse_realism("kr6-rsi");
  EXPECT_EQ(p.name, "kr6-rsi");
  EXPECT_DOUBLE_EQ(p.rsi_cycle_s, 0.004);
  EXPECT_DOUBLE_EQ(p.max_speed_m_s, 2.0);
  EXPECT_DOUBLE_EQ(p.delay_s, 0.030);
  EXPECT_DOUBLE_EQ(p.servo_tau_s, 0.012);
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
  EXPECT_NE(e.find("ideal, kr6-rsi, harsh"), std::string::npos) << e;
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
  // Every kr6-rsi parameter has a source of its own.
  for (const auto& preset : realism_presets()) {
    if (preset.profile.name != "kr6-rsi") continue;
    for (const auto& p : realism_parameters()) {
      bool found = false;
      for (const auto& s : preset.sources) found = found || std::string(s.key) == p.key;
      EXPECT_TRUE(found) << p.key;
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
  EXPECT_NE(describe(kr6).find("realism kr6-rsi: rsi_cycle_s=0.004"), std::string::npos) << describe(kr6);
  EXPECT_NE(describe(kr6).find("delay_s=0.02 "), std::string::npos);
  EXPECT_NE(describe(config_from({})).find("realism ideal"), std::string::npos);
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
