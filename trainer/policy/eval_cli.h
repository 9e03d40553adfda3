#pragma once
// The command line of `vpf eval` (policy evaluation, paper §7): the sim options of
// `vpf sim` that shape the world (robot, heading, action frame, camera, workbench image,
// limits; passed on to eval's own `vpf sim --mode env`), plus what to evaluate and where
// the results go. Defaults follow paper §7:
// the test path, 10 runs, both directions. Torch-free.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/cli_args.h"
#include "trainer/eval/run_trace.h"

namespace vpf::policy {

struct EvalRequest {
  eval::EvalOptions eval;    // sim config, path, runs, direction, seed, step limit
  std::string policy_file;   // a checkpoint; empty with expert
  bool expert = false;       // the path's expert as an oracle (checks the pipeline: ~0 mm)
  std::string json_file;     // empty: no file
  std::string plots_dir;     // empty: no figures
  std::string plots_prefix;  // file name prefix of the figures
  int threads = 1;           // libtorch inference threads
  bool quiet = false;        // no per-run progress lines
  // --drive-env K: run against env K over DDS (a vpf sim --mode env or the gateway) instead
  // of an in-process simulation; the env's own options shape its world.
  std::optional<uint32_t> drive_env;
  // Without --drive-env: the command line of eval's own `vpf sim --mode env` child.
  std::vector<std::string> own_sim_args;
  double env_wait_s = 30;  // --env-wait: how long an env may stay silent
  bool close_env = false;  // --close-env: tell the env to exit after the runs
};

void add_eval_options(CliArgs& args);
// Throws UsageError naming the flag: neither or both of --policy / --expert, a vpf sim
// option that means nothing to eval (--mode, --episodes, ...), bad numbers, and with
// --drive-env a vpf sim option that shapes the in-process world (the env has its own).
EvalRequest eval_request_from(const CliArgs& args);

}  // namespace vpf::policy
