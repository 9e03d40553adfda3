// DDS Security on a robot's domain (robot_gateway/security/make_dds_security.sh): a
// secured `vpf sim --mode env` (the gateway's simulated twin, with the gateway's
// identity and permissions) is driven by a permitted trainer; a participant with a
// certificate from another CA, or with no security at all, cannot make it move.
// DDS domains: 129, 130, 131.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>

#include "pipeline/writer.h"
#include "sim_publisher/env/messages.h"
#include "tests/integration/child_process.h"
#include "tests/integration/dds_test_support.h"

namespace vpf::testing {
namespace {

// The material of the robot's CA, and of a rogue CA (same roles and subject names).
const std::string& security_dir() {
  static const std::string dir = [] {
    const std::string d = ::testing::TempDir() + "vpf_security_" + std::to_string(getpid());
    const std::string script = std::string(VPF_SOURCE_DIR) + "/robot_gateway/security/make_dds_security.sh";
    const std::string command = "bash " + script + " " + d + "/robot > /dev/null && bash " + script + " " + d +
                                "/rogue rogue > /dev/null";
    if (std::system(command.c_str()) != 0) ADD_FAILURE() << "make_dds_security.sh failed";
    return d;
  }();
  return dir;
}

DdsOptions participant_options(uint32_t domain, const std::string& ca, const std::string& profile) {
  DdsOptions options = test_dds(domain);
  if (!ca.empty()) options.profiles_file = security_dir() + "/" + ca + "/vpf_secure_profiles.xml";
  if (!profile.empty()) options.participant_profile = profile;
  return options;
}

ChildProcess secured_env(uint32_t domain) {
  return ChildProcess("vpf-sim", {"--mode", "env", "--path", "test", "--domain", std::to_string(domain),
                                  "--dds-profiles", security_dir() + "/robot/vpf_secure_profiles.xml",
                                  "--dds-profile", "vpf_secure_gateway"});
}

// Resets env 0 and answers its first observation; true if a step result came back.
bool try_to_drive(Participant& participant, std::chrono::seconds patience) {
  Writer<msg::EnvCommand> commands(participant);
  Writer<msg::Action> actions(participant);
  Reader<msg::Observation> observations(participant);
  Reader<msg::StepResult> results(participant);
  const auto deadline = std::chrono::steady_clock::now() + patience;
  while (std::chrono::steady_clock::now() < deadline) {
    msg::EnvCommand reset;
    reset.env_id(0);
    reset.kind(msg::COMMAND_RESET);
    reset.path("test");
    reset.direction(1);
    commands.write(reset);
    Sample<msg::Observation> obs;
    if (!observations.take_one(obs, std::chrono::milliseconds(500))) continue;
    msg::Action action;
    action.key(obs.data.key());
    action.dx_m(0.005);
    action.frame(msg::FRAME_WORKBENCH);
    actions.write(action);
    Sample<msg::StepResult> result;
    if (results.take_one(result, std::chrono::seconds(2))) return true;
  }
  return false;
}

std::string stop_and_summary(ChildProcess& env) {
  env.signal(SIGINT);
  EXPECT_EQ(env.wait(std::chrono::seconds(20)), 0) << env.stderr_text();
  return env.stdout_text();
}

TEST(DdsSecurity, PermittedTrainerDrivesTheSecuredEnvironment) {
  ChildProcess env = secured_env(129);
  Participant trainer(participant_options(129, "robot", "vpf_secure_trainer"));
  EXPECT_TRUE(try_to_drive(trainer, std::chrono::seconds(30))) << env.stderr_text();
  EXPECT_NE(stop_and_summary(env).find("episodes 1"), std::string::npos);
}

TEST(DdsSecurity, CertificateFromAnotherCaCannotDriveIt) {
  ChildProcess env = secured_env(130);
  Participant intruder(participant_options(130, "rogue", "rogue_trainer"));
  EXPECT_FALSE(try_to_drive(intruder, std::chrono::seconds(6)));
  EXPECT_NE(stop_and_summary(env).find("episodes 0"), std::string::npos);
}

TEST(DdsSecurity, UnsecuredParticipantCannotDriveIt) {
  ChildProcess env = secured_env(131);
  Participant plain(participant_options(131, "", ""));
  EXPECT_FALSE(try_to_drive(plain, std::chrono::seconds(6)));
  EXPECT_NE(stop_and_summary(env).find("episodes 0"), std::string::npos);
}

}  // namespace
}  // namespace vpf::testing
