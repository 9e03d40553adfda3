#include "trainer/policy/eval_cli.h"

#include <filesystem>

#include "pipeline/dds_options.h"
#include "pipeline/errors.h"
#include "sim_publisher/env/sim_cli.h"

namespace vpf::policy {
namespace {

// The vpf sim options that shape the world (the rest drive publishing, or go in resets).
constexpr const char* kWorldOptions[] = {
    "robot",    "urdf",       "resample",     "smooth",          "control-step",    "substeps",         "max-speed",
    "max-turn", "heading",    "action-frame", "off-track",       "start-jitter",    "camera-footprint", "brightness",
    "noise",    "line-width", "randomise",    "workbench-image", "workbench-scale", "workbench-origin", "realism"};

// The command line of vpf eval's own `vpf sim --mode env`: the world options as given, the
// DDS options as given (the environment's VPF_* variables it inherits), and the path, so a
// bad path fails as the child starts. Path, direction, seed and step limit go in resets.
std::vector<std::string> own_sim_args(const CliArgs& a, const std::string& path) {
  std::vector<std::string> args;
  for (const char* name : kWorldOptions) {
    if (!a.has(name)) continue;
    args.push_back(std::string("--") + name);
    if (!a.is_switch(name)) args.push_back(a.get(name));
  }
  for (const char* name : {"domain", "dds-profile", "dds-profiles", "discovery-servers"})
    if (a.has(name)) args.insert(args.end(), {std::string("--") + name, a.get(name)});
  args.insert(args.end(), {"--path", path});
  return args;
}

}  // namespace

void add_eval_options(CliArgs& a) {
  a.add_option("policy", "CHECKPOINT", "the checkpoint to evaluate (actor, Eq. 1-2 scaling, action frame)");
  a.add_switch("expert",
               "evaluate the path's expert instead (oracle: ~0 mm, checks the pipeline; also with --drive-env)");
  a.add_option("runs", "N", "closed-loop runs (paper §7: 10), alternating +x / -x with --direction both", "10");
  a.add_option("json", "OUT.json", "write the runs and their summary here (vpf eval compare reads it)");
  a.add_option("plots", "DIR", "write Fig. 8 (trajectories, error along the path) and Fig. 9 (axis power) PNGs");
  a.add_option("plots-prefix", "NAME", "file name prefix of the figures (default: the --json stem, or 'eval')");
  a.add_option("threads", "N", "libtorch inference threads", "1");
  a.add_option("drive-env", "K",
               "run against env K over DDS (`vpf sim --mode env --env-id K` or `vpf gateway`) instead of eval's own "
               "`vpf sim --mode env` child; --path, --direction, --seed, --max-steps go to its resets, the env's "
               "options shape its world");
  a.add_option("env-wait", "S", "with --drive-env: give up when the env stays silent S seconds", "30");
  a.add_switch("close-env", "with --drive-env: tell the env to exit after the runs");
  add_dds_options(a);
  // The world's options are `vpf sim`'s, with paper §7's test path and both directions.
  sim::add_sim_options(a, sim::SimOptionScope::world);
  a.hint_unknown("episodes", "vpf eval counts runs (give --runs N)");
  for (const char* publishing : {"mode", "env-id", "rate-hz", "wait-subscribers", "wait-timeout", "render-to",
                                 "autostart", "batch", "camera-fps", "corrective"})
    a.hint_unknown(publishing,
                   "a vpf sim option that vpf eval does not take: eval runs its own env (or drives "
                   "one with --drive-env K)");
}

EvalRequest eval_request_from(const CliArgs& a) {
  EvalRequest r;
  r.eval.sim = sim::sim_config_from(a);  // first: `--realism help` answers without a policy
  r.policy_file = a.get("policy");
  r.expert = a.get_switch("expert");
  if (r.expert == !r.policy_file.empty()) throw UsageError("give exactly one of '--policy CHECKPOINT' and '--expert'");
  r.eval.path = a.get("path");
  r.eval.direction = a.get("direction") == "both" ? 0 : r.eval.sim.direction;
  r.eval.seed = r.eval.sim.seed;
  r.eval.max_steps = r.eval.sim.max_steps;
  const int64_t runs = a.get_int("runs");
  if (runs < 1 || runs > 100000)
    throw UsageError("option '--runs' must be in [1, 100000], got '" + a.get("runs") + "'");
  r.eval.runs = static_cast<int>(runs);
  r.eval.policy_name = r.expert ? "expert" : r.policy_file;
  r.json_file = a.get("json");
  r.plots_dir = a.get("plots");
  r.plots_prefix = a.has("plots-prefix") ? a.get("plots-prefix")
                   : r.json_file.empty() ? "eval"
                                         : std::filesystem::path(r.json_file).stem().string();
  const int64_t threads = a.get_int("threads");
  if (threads < 1 || threads > 256)
    throw UsageError("option '--threads' must be in [1, 256], got '" + a.get("threads") + "'");
  r.threads = static_cast<int>(threads);
  r.quiet = r.eval.sim.quiet;
  if (a.has("drive-env")) {
    const int64_t env = a.get_int("drive-env");
    if (env < 0 || env > 4294967294LL)
      throw UsageError("option '--drive-env' must be an env id in [0, 4294967294], got '" + a.get("drive-env") + "'");
    r.drive_env = static_cast<uint32_t>(env);
    // These shape the world of vpf eval's own simulation; the env has its own.
    for (const char* world : kWorldOptions)
      if (a.has(world))
        throw UsageError(std::string("option '--") + world +
                         "' shapes vpf eval's own simulation; with --drive-env the env " +
                         "has its own (give it to that `vpf sim --mode env` or the gateway's config)");
  } else {
    r.own_sim_args = own_sim_args(a, r.eval.path);
  }
  const double wait_s = a.get_double("env-wait");
  if (!(wait_s >= 0.1 && wait_s <= 86400))
    throw UsageError("option '--env-wait' must be in [0.1, 86400], got '" + a.get("env-wait") + "'");
  r.env_wait_s = wait_s;
  r.close_env = a.get_switch("close-env");
  if ((a.has("env-wait") || r.close_env) && !r.drive_env)
    throw UsageError("options '--env-wait' and '--close-env' go with '--drive-env K'");
  return r;
}

}  // namespace vpf::policy
