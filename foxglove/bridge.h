#pragma once
// `vpf bridge`: the live vpf topics for Foxglove, over the Foxglove WebSocket protocol.
// Every vpf data topic is a channel of its own (schema: the vpf IDL, messages: the CDR
// bytes as they came over DDS), and each observation is also served as Foxglove's camera
// image and TCP transforms (foxglove/observation_views.h: the channels a recording has),
// so that Foxglove's Image and 3D panels show the robot live. Work is done only for
// channels some client subscribed to.

#include <cstdint>
#include <functional>
#include <vector>

#include "foxglove/ws_server.h"
#include "pipeline/participant.h"
#include "recorder/topic_catalog.h"

namespace vpf::foxglove {

struct BridgeOptions {
  ServerOptions server;
  std::vector<const recorder::TopicInfo*> topics;  // vpf topics to serve
  bool foxglove_views = true;                      // camera and transform channels per env
  double duration_s = 0;                           // 0: until SIGINT / SIGTERM
  double status_interval_s = 10;                   // a status line this often (0: never)
};

struct BridgeSummary {
  ServerStats server;
  uint64_t samples_received = 0;
};

// Serves until stopped. `on_listening` gets the port once clients can connect.
BridgeSummary run_bridge(const BridgeOptions& options, Participant& participant,
                         const std::function<void(uint16_t port)>& on_listening);

}  // namespace vpf::foxglove
