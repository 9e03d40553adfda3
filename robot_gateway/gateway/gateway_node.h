#pragma once
// The gateway's DDS half: the real robot as a twin of `vpf sim --mode env`, by
// construction: the env protocol's one implementation (env_server/env_server.h) serving
// the robot backend (gateway_backend.h).

#include <cstdint>

#include "env_server/env_server.h"
#include "pipeline/participant.h"
#include "robot_gateway/gateway/frame_source.h"
#include "robot_gateway/gateway/gateway_backend.h"
#include "robot_gateway/gateway/gateway_config.h"
#include "robot_gateway/gateway/rsi_server.h"

namespace vpf::gateway {

struct NodeCounters {
  std::uint64_t episodes = 0, steps = 0, stale_actions = 0, invalid_actions = 0;
  std::uint64_t refused_resets = 0, ignored_turns = 0, step_timeouts = 0, robot_states = 0, camera_stops = 0;
};

class GatewayNode {
 public:
  GatewayNode(const GatewayConfig& config, Participant& participant, RsiServer& rsi, FrameSource* camera);

  // One pass: commands, actions, step completion. Waits at most ~2 ms.
  void poll() { server_.poll(); }
  bool closed() const { return server_.closed(); }        // a COMMAND_CLOSE arrived
  void end_episode_stopped() { server_.stop_episode(); }  // shutdown: a running episode ends as STOPPED
  void flush();
  NodeCounters counters() const;
  bool running() const { return server_.running(); }

 private:
  GatewayBackend backend_;
  env::EnvServer server_;
};

}  // namespace vpf::gateway
