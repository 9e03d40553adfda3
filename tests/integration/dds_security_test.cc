// DDS Security on a robot's domain (robot_gateway/security/make_dds_security.sh): a
// secured `vpf sim --mode env` (the gateway's simulated twin, with the gateway's
// identity and permissions) is driven by a permitted trainer; a participant with a
// certificate from another CA, or with no security at all, cannot make it move.
// The same for the real gateway process, between the RSI emulator and the trainer.
// DDS domains: 129, 130, 131, 132, 133.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>

#include "pipeline/writer.h"
#include "sim_publisher/env/messages.h"
#include "tests/integration/child_process.h"
#include "tests/integration/dds_test_support.h"
#include "tests/integration/gateway_test_support.h"

namespace vpf::testing {
namespace {

// The material of the robot's CA, and of a rogue CA (same roles and subject names).
const std::string& security_dir() {
  static const std::string dir = [] {
    const std::string d = ::testing::TempDir() + "vpf_security_" + std::to_string(getpid());
    const std::string script = std::string(VPF_SOURCE_DIR) + "/robot_gateway/security/make_dds_security.sh";
    const std::string command =
        "bash " + script + " " + d + "/robot > /dev/null && bash " + script + " " + d + "/rogue rogue > /dev/null";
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
  return ChildProcess("vpf-sim",
                      {"--mode", "env", "--path", "test", "--domain", std::to_string(domain), "--dds-profiles",
                       security_dir() + "/robot/vpf_secure_profiles.xml", "--dds-profile", "vpf_secure_gateway"});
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

// The real gateway with the gateway's identity, its RSI side driven by the emulator.
// Returns how far the emulated TCP moved in x (mm) while `who` tried to drive it.
double gateway_motion_mm(uint32_t domain, int port, const std::string& ca, const std::string& profile,
                         std::chrono::seconds patience) {
  // The reset names a path; the arm starts where it stands, so any motion is the granted step.
  const std::string config =
      write_gateway_config("secure_" + std::to_string(domain), port,
                           "camera:\n  source: " + write_camera_image() + "\nenv:\n  move_to_start: false\n");
  auto gateway = start_gateway(
      config, domain, gateway_temp_file("secure.json"),
      {"--dds-profiles", security_dir() + "/robot/vpf_secure_profiles.xml", "--dds-profile", "vpf_secure_gateway"});
  EmulatorThread emulator(emulator_for(port), 1'000'000);
  {
    Participant who(participant_options(domain, ca, profile));
    try_to_drive(who, patience);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // let a granted step finish
  }
  emulator.stop();
  emulator.join();
  gateway->signal(SIGTERM);
  EXPECT_EQ(gateway->wait(std::chrono::seconds(15)), 0) << gateway->stderr_text();
  return emulator.tcp().x_mm - emulator_for(port).start_tcp.x_mm;
}

TEST(DdsSecurity, PermittedTrainerMovesTheRealGateway) {
  EXPECT_NEAR(gateway_motion_mm(132, 49660, "robot", "vpf_secure_trainer", std::chrono::seconds(30)), 5.0, 0.6);
}

TEST(DdsSecurity, UnsecuredParticipantCannotMoveTheRealGateway) {
  EXPECT_EQ(gateway_motion_mm(133, 49661, "", "", std::chrono::seconds(6)), 0.0);
}

}  // namespace
}  // namespace vpf::testing
