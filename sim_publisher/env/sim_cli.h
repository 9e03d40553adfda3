#pragma once
// `vpf sim` flags <-> SimConfig. Every flag's default is the SimConfig default.

#include "pipeline/cli_args.h"
#include "sim_publisher/env/sim_config.h"

namespace vpf::sim {

void add_sim_options(CliArgs& args);
SimConfig sim_config_from(const CliArgs& args);  // throws UsageError naming the flag

}  // namespace vpf::sim
