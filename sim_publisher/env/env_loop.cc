// `vpf sim --mode env`: the simulation as a lock-step RL environment on DDS, served by the
// protocol's one implementation (env_server/) with the Bullet world as its backend.
#include <cstdio>

#include "env_server/env_server.h"
#include "pipeline/clock.h"
#include "pipeline/stop.h"
#include "sim_publisher/env/sim_env_backend.h"
#include "sim_publisher/env/sim_node.h"

namespace vpf::sim {

RunSummary run_env(const SimConfig& config, Participant& participant) {
  const int64_t start_ns = steady_clock_ns();
  SimEnvBackend backend(config, participant);
  env::EnvServerOptions options;
  options.env_id = config.env_id;
  options.action_wait = std::chrono::milliseconds(5);
  options.idle_wait = kStopPollInterval;
  options.log_episodes = !config.quiet;
  env::EnvServer server(options, participant, backend);
  if (config.autostart) server.begin({config.path, config.direction, config.seed, 0}, msg::MODE_ROLLOUT);
  if (!config.quiet)
    std::fprintf(stderr, "vpf sim [env %u]: ready, waiting for %s on vpf/env_command\n", config.env_id,
                 server.running() ? "actions on vpf/action or a reset" : "a reset");
  while (!stop_requested() && !server.closed()) server.poll();
  server.stop_episode();
  const bool all = server.flush(std::chrono::seconds(5)) & backend.flush(std::chrono::seconds(5));
  if (!all && !stop_requested())
    std::fprintf(stderr, "vpf sim: warning: a reliable reader did not acknowledge every sample within 5 s\n");

  RunSummary summary = backend.summary();
  const env::EnvServerCounters& c = server.counters();
  summary.stale_actions = c.stale_actions;
  summary.invalid_actions = c.invalid_actions;
  summary.rejected_resets = c.refused_resets;
  summary.wall_s = (steady_clock_ns() - start_ns) * 1e-9;
  return summary;
}

}  // namespace vpf::sim
