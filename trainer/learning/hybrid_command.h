#pragma once
// `vpf train hybrid`: the paper's method (paper §6) as a thin composition: `vpf train sl`
// (collection + training to --sl-epochs, checkpoint) then `vpf train ppo --init` that
// checkpoint for --ppo-epochs episodes. Torch-free.

#include <string>
#include <vector>

namespace vpf::trainer {

struct HybridPlan {
  std::vector<std::string> sl_args, ppo_args;  // each starts with its mode ("sl", "ppo")
  std::string sl_checkpoint;                   // what SL leaves and PPO starts from
};

// Splits the hybrid command line: --out/--sl-epochs/--ppo-epochs are the hybrid's own;
// DDS options, --threads, --seed, --wait-timeout, --quiet and --no-status go to both;
// PPO-only options (ppo_only_option_names) to PPO; the rest to SL, whose parser
// rejects what it does not know. Throws UsageError for a missing value.
HybridPlan plan_hybrid(int argc, const char* const* argv);

// argv[0] is "hybrid".
int run_hybrid_command(int argc, const char* const* argv);

}  // namespace vpf::trainer
