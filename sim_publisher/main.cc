// vpf sim: the Bullet simulation publisher (see sim_publisher/env/sim_node.h).
#include <cstdio>

#include "pipeline/cli_args.h"
#include "pipeline/command_main.h"
#include "pipeline/dds_options.h"
#include "pipeline/participant.h"
#include "pipeline/stop.h"
#include "sim_publisher/env/camera_twin.h"
#include "sim_publisher/env/sim_cli.h"
#include "sim_publisher/env/sim_node.h"

int main(int argc, char** argv) {
  vpf::exit_skipping_teardown(vpf::run_command("vpf sim", [&] {
    vpf::CliArgs args(
        "vpf sim",
        "Simulate a robot whose tool camera follows a line on a workbench, over DDS.\n"
        "  vpf sim --mode expert --path train|test|NAME|generated|FILE.csv [--robot irb4600|kr6r900] [--episodes N]\n"
        "  vpf sim --mode env --env-id K      (driven by vpf/env_command and vpf/action)\n"
        "  vpf sim --mode camera --env-id K --path FILE.csv   (the camera twin of env K)\n"
        "  vpf sim --render-to DIR            (also write the camera frames as PNG)");
    vpf::add_dds_options(args);
    vpf::sim::add_sim_options(args);
    if (!args.parse(argc, argv)) return vpf::kExitOk;
    const vpf::sim::SimConfig config = vpf::sim::sim_config_from(args);
    vpf::install_stop_signals();
    vpf::Participant participant(vpf::dds_options_from(args, "vpf sim"));
    if (!config.quiet)
      std::fprintf(stderr, "vpf sim: domain %u, profile %s\n  %s\n", participant.options().domain_id,
                   participant.options().participant_profile.c_str(), vpf::sim::describe(config).c_str());
    if (config.mode == vpf::sim::SimMode::camera) {
      const vpf::sim::CameraTwinSummary twin = vpf::sim::run_camera(config, participant);
      std::printf("vpf sim summary: %s\n", vpf::sim::describe(twin).c_str());
      return vpf::kExitOk;
    }
    const vpf::sim::RunSummary summary = config.mode == vpf::sim::SimMode::expert
                                             ? vpf::sim::run_expert(config, participant)
                                             : vpf::sim::run_env(config, participant);
    std::printf("vpf sim summary: %s\n", vpf::sim::describe(summary).c_str());
    return vpf::kExitOk;
  }));
}
