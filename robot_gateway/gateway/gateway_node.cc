#include "robot_gateway/gateway/gateway_node.h"

#include <chrono>

namespace vpf::gateway {
namespace {

env::EnvServerOptions server_options(const GatewayConfig& config) {
  env::EnvServerOptions o;
  o.env_id = config.env.env_id;
  o.action_wait = std::chrono::milliseconds(2);  // the RSI cycle thread moves on meanwhile
  o.idle_wait = std::chrono::milliseconds(2);
  o.log_episodes = true;
  return o;
}

}  // namespace

GatewayNode::GatewayNode(const GatewayConfig& config, Participant& participant, RsiServer& rsi, FrameSource* camera)
    : backend_(config, participant, rsi, camera), server_(server_options(config), participant, backend_) {}

NodeCounters GatewayNode::counters() const {
  const env::EnvServerCounters& s = server_.counters();
  const BackendCounters b = backend_.counters();
  NodeCounters c;
  c.episodes = s.episodes;
  c.steps = s.steps;
  c.stale_actions = s.stale_actions;
  c.invalid_actions = s.invalid_actions;
  c.refused_resets = s.refused_resets;
  c.ignored_turns = b.ignored_turns;
  c.step_timeouts = b.step_timeouts;
  c.robot_states = b.robot_states;
  c.camera_stops = b.camera_stops;
  return c;
}

void GatewayNode::flush() {
  const auto timeout = std::chrono::seconds(3);
  backend_.flush(timeout);
  server_.flush(timeout);
}

}  // namespace vpf::gateway
