#include "robot_gateway/gateway/gateway_summary.h"

#include <sstream>

namespace vpf::gateway {

std::string summary_json(const RsiServer& rsi, const GatewayNode& node, bool at_rest, const FrameSource* camera) {
  const RsiCounters& c = rsi.counters();
  const NodeCounters& n = node.counters();
  std::ostringstream out;
  out << "{\"datagrams\":" << c.datagrams.load() << ",\"answered\":" << c.answered.load()
      << ",\"dropped\":{\"malformed\":" << c.dropped[static_cast<int>(DropReason::kMalformed)].load()
      << ",\"oversized\":" << c.dropped[static_cast<int>(DropReason::kOversized)].load()
      << ",\"duplicate_ipoc\":" << c.dropped[static_cast<int>(DropReason::kDuplicateIpoc)].load() << "}"
      << ",\"parse_errors\":{";
  bool first = true;
  for (int i = 1; i < 16; ++i) {
    const auto count = c.parse_errors[i].load();
    if (count == 0) continue;
    out << (first ? "" : ",") << '"' << to_string(static_cast<ParseError>(i)) << "\":" << count;
    first = false;
  }
  out << "},\"send_failures\":" << c.send_failures.load() << ",\"ipoc_restarts\":" << c.ipoc_restarts.load()
      << ",\"watchdog_stops\":" << c.watchdog_stops.load()
      << ",\"max_reply_us\":" << c.max_handle_ns.load() * 1e-3 << ",\"episodes\":" << n.episodes
      << ",\"steps\":" << n.steps << ",\"stale_actions\":" << n.stale_actions
      << ",\"invalid_actions\":" << n.invalid_actions << ",\"refused_resets\":" << n.refused_resets
      << ",\"step_timeouts\":" << n.step_timeouts << ",\"robot_states\":" << n.robot_states
      << ",\"camera_frames\":" << (camera ? camera->frames_grabbed() : 0) << ",\"camera_stops\":" << n.camera_stops
      << ",\"at_rest\":" << (at_rest ? "true" : "false") << "}";
  return out.str();
}

}  // namespace vpf::gateway
