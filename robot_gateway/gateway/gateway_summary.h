#pragma once
// The gateway's end-of-run counters as one JSON object (for scripts, tests and the log).

#include <string>

#include "robot_gateway/gateway/frame_source.h"
#include "robot_gateway/gateway/gateway_node.h"
#include "robot_gateway/gateway/rsi_server.h"

namespace vpf::gateway {

std::string summary_json(const RsiServer& rsi, const GatewayNode& node, bool at_rest, const FrameSource* camera);

}  // namespace vpf::gateway
