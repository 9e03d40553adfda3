#include "robot_gateway/gateway/gateway_summary.h"

#include "pipeline/json.h"

namespace vpf::gateway {

std::string summary_json(const RsiServer& rsi, const GatewayNode& node, bool at_rest, const FrameSource* camera) {
  const RsiCounters& c = rsi.counters();
  const NodeCounters& n = node.counters();
  const auto dropped = [&](DropReason reason) { return c.dropped[static_cast<int>(reason)].load(); };
  Json parse_errors = Json::object();
  for (int i = 1; i < 16; ++i)
    if (const auto count = c.parse_errors[i].load()) parse_errors[to_string(static_cast<ParseError>(i))] = count;
  const Json doc{{"datagrams", c.datagrams.load()},
                 {"answered", c.answered.load()},
                 {"dropped",
                  {{"malformed", dropped(DropReason::kMalformed)},
                   {"oversized", dropped(DropReason::kOversized)},
                   {"duplicate_ipoc", dropped(DropReason::kDuplicateIpoc)}}},
                 {"parse_errors", std::move(parse_errors)},
                 {"send_failures", c.send_failures.load()},
                 {"ipoc_restarts", c.ipoc_restarts.load()},
                 {"watchdog_stops", c.watchdog_stops.load()},
                 {"max_reply_us", c.max_handle_ns.load() * 1e-3},
                 {"episodes", n.episodes},
                 {"steps", n.steps},
                 {"stale_actions", n.stale_actions},
                 {"invalid_actions", n.invalid_actions},
                 {"refused_resets", n.refused_resets},
                 {"step_timeouts", n.step_timeouts},
                 {"robot_states", n.robot_states},
                 {"camera_frames", camera ? camera->frames_grabbed() : 0},
                 {"camera_stops", n.camera_stops},
                 {"at_rest", at_rest}};
  return dump_json(doc, -1, "vpf gateway summary");
}

}  // namespace vpf::gateway
