// vpf train: learning from DDS streams. `vpf train sl` is supervised learning
// (trainer/learning/sl_command.h), `vpf train ppo` reinforcement learning
// (ppo_command.h), `vpf train hybrid` both in turn (hybrid_command.h);
// `vpf train --describe` prints the networks.
// Torch-free on purpose: this file compiles in a second.
#include <cstdio>
#include <string>

#include "pipeline/cli_args.h"
#include "pipeline/command_main.h"
#include "pipeline/errors.h"
#include "trainer/learning/hybrid_command.h"
#include "trainer/learning/ppo_command.h"
#include "trainer/learning/sl_command.h"
#include "trainer/nets/network_summary.h"

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "sl")
    return vpf::run_command("vpf train sl", [&] { return vpf::trainer::run_sl_command(argc - 1, argv + 1); });
  if (argc >= 2 && std::string(argv[1]) == "ppo")
    return vpf::run_command("vpf train ppo", [&] { return vpf::trainer::run_ppo_command(argc - 1, argv + 1); });
  if (argc >= 2 && std::string(argv[1]) == "hybrid")
    return vpf::run_command("vpf train hybrid", [&] { return vpf::trainer::run_hybrid_command(argc - 1, argv + 1); });
  return vpf::run_command("vpf train", [&] {
    vpf::CliArgs args(
        "vpf train",
        "Train the path-following actor (and critic) from DDS streams.\n"
        "  vpf train sl [options]     supervised learning from expert pairs (vpf train sl --help)\n"
        "  vpf train ppo [options]    PPO from an SL actor, driving vpf sim --mode env (vpf train ppo --help)\n"
        "  vpf train hybrid [options] SL to --sl-epochs, then PPO from it (vpf train hybrid --help)\n"
        "  vpf train --describe       every layer of the actor and critic, shapes and parameters");
    args.add_switch("describe", "print the networks (paper Tables I and III) and exit");
    args.allow_positionals("MODE", 0, 1);
    if (!args.parse(argc, argv)) return vpf::kExitOk;
    if (!args.positionals().empty())
      throw vpf::UsageError("unknown training mode '" + args.positionals()[0] + "' (this build has: sl, ppo, hybrid)");
    if (!args.get_switch("describe"))
      throw vpf::UsageError("nothing to do: give a mode (sl, ppo, hybrid) or --describe");
    std::fputs(vpf::trainer::format_summary(vpf::trainer::summarise_actor()).c_str(), stdout);
    std::fputs("\n", stdout);
    std::fputs(vpf::trainer::format_summary(vpf::trainer::summarise_critic()).c_str(), stdout);
    return vpf::kExitOk;
  });
}
