#pragma once
// `vpf sim` flags <-> SimConfig. Every flag's default is the SimConfig default.

#include "pipeline/cli_args.h"
#include "sim_publisher/env/sim_config.h"

namespace vpf::sim {

// sim: every `vpf sim` option. world: those that shape the simulated world, the path and the
// episodes (what `vpf eval` gives its own env), with paper §7's test defaults (test path, both
// directions); publishing, waiting, rendering and the corrective samples are left out.
enum class SimOptionScope { sim, world };
void add_sim_options(CliArgs& args, SimOptionScope scope = SimOptionScope::sim);
SimConfig sim_config_from(const CliArgs& args);  // throws UsageError naming the flag

}  // namespace vpf::sim
