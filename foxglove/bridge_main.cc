// vpf bridge: the live vpf topics for Foxglove over its WebSocket protocol (foxglove/bridge.h).
#include <cstdio>

#include "foxglove/bridge.h"
#include "pipeline/cli_args.h"
#include "pipeline/command_main.h"
#include "pipeline/errors.h"
#include "pipeline/stop.h"
#include "recorder/recorder_cli.h"

int main(int argc, char** argv) {
  using namespace vpf;
  return run_command("vpf bridge", [&] {
    CliArgs args(
        "vpf bridge",
        "Serve the live vpf topics to Foxglove (Foxglove WebSocket protocol, foxglove.websocket.v1).\n"
        "  vpf bridge [--port 8765] [--address 0.0.0.0] [--topics a,b] [--domain D]\n"
        "Then open Foxglove, \"Open connection\", Foxglove WebSocket, ws://ROBOT-PC:8765.\n"
        "Channels: every vpf topic (vpf IDL schemas, CDR) and, per environment N, foxglove/envN/camera\n"
        "(foxglove::RawImage) and foxglove/envN/tf (foxglove::FrameTransform: workbench -> envN/tcp -> envN/camera).");
    add_dds_options(args);
    args.add_option("port", "P", "TCP port to listen on (0: any free port, printed at start)", "8765");
    args.add_option("address", "IP", "address to listen on (0.0.0.0: every interface; 127.0.0.1: this host only)",
                    "0.0.0.0");
    args.add_option("topics", "a,b", "vpf topics to serve (default: every vpf data topic)");
    args.add_switch("no-foxglove", "serve the vpf topics only, without the camera and transform channels");
    args.add_option("client-queue", "MB", "per client: messages beyond this many MB not yet sent are dropped", "16");
    args.add_option("duration", "S", "stop after S seconds (0: until Ctrl-C)", "0");
    args.add_option("status-interval", "S", "print a status line this often (0: never)", "10");
    args.add_switch("quiet", "no start, status or summary lines");
    args.set_range("port", 0, 65535);
    args.set_range("client-queue", 0.001, 1e6);
    args.set_range("duration", 0, 1e9);
    args.set_range("status-interval", 0, 1e9);
    if (!args.parse(argc, argv)) return kExitOk;

    foxglove::BridgeOptions options;
    options.server.port = static_cast<uint16_t>(args.get_uint("port"));
    options.server.address = args.get("address");
    options.server.client_queue_bytes = static_cast<size_t>(args.get_double("client-queue") * (1 << 20));
    options.topics = recorder::parse_topic_list(args.get("topics"));
    options.foxglove_views = !args.get_switch("no-foxglove");
    options.duration_s = args.get_double("duration");
    options.status_interval_s = args.get_double("status-interval");
    const bool quiet = args.get_switch("quiet");
    if (quiet) options.status_interval_s = 0;

    install_stop_signals();
    Participant participant(dds_options_from(args, "vpf bridge"));
    const foxglove::BridgeSummary summary = foxglove::run_bridge(options, participant, [&](uint16_t listening_port) {
      // Always printed: with --port 0 this line is how a caller learns the port.
      std::fprintf(stderr, "vpf bridge: serving ws://%s:%u (DDS domain %u, %zu topic(s)); Ctrl-C to stop\n",
                   options.server.address.c_str(), listening_port, participant.options().domain_id,
                   options.topics.size());
    });
    if (!quiet)
      std::printf("vpf bridge summary: %llu client(s) served, %llu DDS samples in, %llu messages sent, %llu dropped\n",
                  static_cast<unsigned long long>(summary.server.clients_connected),
                  static_cast<unsigned long long>(summary.samples_received),
                  static_cast<unsigned long long>(summary.server.messages_sent),
                  static_cast<unsigned long long>(summary.server.messages_dropped));
    return kExitOk;
  });
}
