// vpf_test_env_driver: the trainer's side of one scripted exchange with an env (a gateway or
// a sim), for tests that must run it on an emulated host of its own (a process there, not
// a thread of the test): reset, answer the first observation with one action, wait, then
// reset again and report the pose of the new episode's first observation. Prints one line
// per event on stdout; exits 1 when the env does not answer in time.
#include <chrono>
#include <cstdio>
#include <thread>

#include "pipeline/cli_args.h"
#include "pipeline/command_main.h"
#include "pipeline/errors.h"
#include "pipeline/participant.h"
#include "pipeline/reader.h"
#include "pipeline/writer.h"

namespace vpf {
namespace {

msg::EnvCommand reset_command(uint32_t env_id) {
  msg::EnvCommand c;
  c.env_id(env_id);
  c.kind(msg::COMMAND_RESET);
  c.direction(1);
  return c;
}

// The first observation of an episode other than `previous_episode` (-1: any).
bool first_observation(Reader<msg::Observation>& observations, uint32_t env_id, long previous_episode,
                       std::chrono::seconds timeout, Sample<msg::Observation>& out) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (!observations.take_one(out, std::chrono::milliseconds(100))) continue;
    const msg::StepKey& key = out.data.key();
    if (key.env_id() == env_id && key.step() == 0 && static_cast<long>(key.episode()) != previous_episode) return true;
  }
  return false;
}

int drive(const CliArgs& args) {
  const uint32_t env_id = static_cast<uint32_t>(args.get_int("env-id"));
  const auto timeout = std::chrono::seconds(args.get_int("timeout-s"));
  Participant participant(dds_options_from(args, "vpf test env driver"));
  Writer<msg::EnvCommand> commands(participant);
  Writer<msg::Action> actions(participant);
  Reader<msg::Observation> observations(participant);
  if (!commands.wait_for_readers(1, timeout)) throw InputError("no env reads vpf/env_command");
  commands.write(reset_command(env_id));
  Sample<msg::Observation> first;
  if (!first_observation(observations, env_id, -1, timeout, first)) throw InputError("no first observation");
  msg::Action action;
  action.key(first.data.key());
  action.dx_m(args.get_double("dx-m"));
  action.frame(msg::FRAME_WORKBENCH);
  action.source(msg::SOURCE_POLICY);
  actions.write(action);
  // Acknowledged, so a test may cut the network the moment this line appears.
  if (!actions.wait_acknowledged(timeout)) throw InputError("the action was not acknowledged");
  std::printf("action sent: episode %u from x_m %.6f\n", static_cast<unsigned>(first.data.key().episode()),
              first.data.tcp().x_m());
  std::fflush(stdout);
  std::this_thread::sleep_for(std::chrono::duration<double>(args.get_double("hold-s")));
  commands.write(reset_command(env_id));
  Sample<msg::Observation> again;
  if (!first_observation(observations, env_id, static_cast<long>(first.data.key().episode()), timeout, again))
    throw InputError("no observation after the second reset");
  std::printf("observation after reset: episode %u at x_m %.6f\n", static_cast<unsigned>(again.data.key().episode()),
              again.data.tcp().x_m());
  return kExitOk;
}

}  // namespace
}  // namespace vpf

int main(int argc, char** argv) {
  using namespace vpf;
  return run_command("vpf_test_env_driver", [&] {
    CliArgs args("vpf_test_env_driver", "Reset env K, send one action, wait, reset again (a test tool).");
    add_dds_options(args);
    args.add_option("env-id", "K", "the env to drive", "0");
    args.add_option("dx-m", "M", "the one action's move along +x", "0.5");
    args.add_option("hold-s", "S", "wait this long before the second reset", "10");
    args.add_option("timeout-s", "S", "how long to wait for each answer", "60");
    if (!args.parse(argc, argv)) return kExitOk;
    return drive(args);
  });
}
