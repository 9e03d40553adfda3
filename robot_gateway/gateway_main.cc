// vpf gateway: KUKA RSI <-> DDS on the robot PC (see robot_gateway/gateway/*.h).
#include <sys/mman.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <thread>

#include "pipeline/cli_args.h"
#include "pipeline/clock.h"
#include "pipeline/command_main.h"
#include "pipeline/dds_options.h"
#include "pipeline/errors.h"
#include "pipeline/participant.h"
#include "pipeline/stop.h"
#include "robot_gateway/gateway/camera_source.h"
#include "robot_gateway/gateway/dds_camera_source.h"
#include "robot_gateway/gateway/gateway_config.h"
#include "robot_gateway/gateway/gateway_node.h"
#include "robot_gateway/gateway/gateway_summary.h"
#include "robot_gateway/gateway/rsi_server.h"

namespace vpf::gateway {
namespace {

constexpr double kShutdownLimitS = 3.0;  // the longest we keep answering to bring the TCP to rest

void add_options(CliArgs& args) {
  args.add_option("config", "FILE", "gateway configuration (YAML; see robot_gateway/config/gateway.yaml)");
  args.add_option("rsi-port", "PORT", "override rsi.port");
  args.add_option("camera", "SOURCE", "override camera.source (none, a device, an image or video file, dds)");
  args.add_option("duration", "S", "stop after S seconds (0: until Ctrl-C or COMMAND_CLOSE)", "0");
  args.add_option("summary-json", "FILE", "write the run's counters as JSON when the gateway stops");
  args.add_switch("quiet", "no status line every second");
}

void print_status(const GatewayConfig& config, const RsiServer& rsi, const GatewayNode& node) {
  const RsiCounters& c = rsi.counters();
  CycleSnapshot s;
  const bool heard = rsi.snapshot(s) != 0;
  const double silent_s = heard ? (steady_clock_ns() - s.receive_ns) * 1e-9 : 0;
  if (!heard || silent_s > config.rsi.controller_timeout_s) {
    std::fprintf(stderr, "vpf gateway: waiting for the controller: no <Rob> datagram on udp port %u%s\n", rsi.port(),
                 heard ? (" for " + std::to_string(static_cast<int>(silent_s)) + " s").c_str() : " yet");
    return;
  }
  std::fprintf(stderr,
               "vpf gateway: %llu cycles answered, %llu dropped, worst reply %.0f us; %llu episodes, %llu steps\n",
               static_cast<unsigned long long>(c.answered.load()), static_cast<unsigned long long>(c.dropped_total()),
               c.max_handle_ns.load() * 1e-3, static_cast<unsigned long long>(node.counters().episodes),
               static_cast<unsigned long long>(node.counters().steps));
}

// Keeps answering cycles (the cycle thread does) until the TCP stands still, or the
// controller stops sending, or the time limit passes.
bool bring_to_rest(RsiServer& rsi, GatewayNode& node) {
  rsi.begin_shutdown();
  const int64_t start_ns = steady_clock_ns();
  CycleSnapshot s;
  while ((steady_clock_ns() - start_ns) * 1e-9 < kShutdownLimitS) {
    node.poll();
    if (rsi.snapshot(s) == 0) return true;  // no controller ever talked: nothing moves
    const bool controller_gone = (steady_clock_ns() - s.receive_ns) * 1e-9 > 0.2;
    if (s.shutting_down && s.move.speed_m_s == 0) return true;
    if (controller_gone) return true;  // its RSI timeout stops the robot by itself
  }
  return false;
}

int run(const CliArgs& args) {
  if (!args.has("config")) throw UsageError("--config FILE is required (see robot_gateway/config/gateway.yaml)");
  GatewayConfig config = load_gateway_config(args.get("config"));
  if (args.has("rsi-port")) {
    const uint64_t port = args.get_uint("rsi-port");
    if (port < 1 || port > 65535) throw UsageError("--rsi-port: must be 1..65535");
    config.rsi.port = static_cast<uint16_t>(port);
  }
  if (args.has("camera")) config.camera.source = args.get("camera");
  const double duration_s = args.get_double("duration");
  const bool quiet = args.get_switch("quiet");
  install_stop_signals();

  if (config.rsi.realtime_priority > 0 && mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    std::fprintf(stderr, "vpf gateway: warning: mlockall failed (%s): page faults may delay replies\n",
                 std::strerror(errno));
  RsiServer rsi(config);
  Participant participant(dds_options_from(args, "vpf gateway"));
  std::unique_ptr<FrameSource> camera;
  if (config.camera.source == "dds")
    camera = std::make_unique<DdsCameraSource>(participant, config.env.env_id);
  else if (config.camera.source != "none")
    camera = std::make_unique<CameraSource>(config.camera, rsi);
  GatewayNode node(config, participant, rsi, camera.get());
  rsi.start();
  if (!rsi.scheduling_warning().empty())
    std::fprintf(stderr, "vpf gateway: warning: %s\n", rsi.scheduling_warning().c_str());
  if (camera) camera->start();
  std::fprintf(stderr,
               "vpf gateway: RSI on udp %s:%u (%.0f ms cycle, max %.2f m/s), camera: %s, DDS domain %u, env %u\n",
               config.rsi.listen_address.c_str(), rsi.port(), config.limits.cycle_s * 1e3, config.limits.max_speed_m_s,
               camera ? camera->description().c_str() : "none", participant.options().domain_id, config.env.env_id);

  const int64_t start_ns = steady_clock_ns();
  int64_t next_status_ns = start_ns + 1'000'000'000;
  while (!stop_requested() && !node.closed() &&
         (duration_s <= 0 || (steady_clock_ns() - start_ns) * 1e-9 < duration_s)) {
    node.poll();
    if (!quiet && steady_clock_ns() >= next_status_ns) {
      print_status(config, rsi, node);
      next_status_ns += 1'000'000'000;
    }
  }
  node.end_episode_stopped();
  const bool at_rest = bring_to_rest(rsi, node);
  rsi.stop();
  if (camera) camera->stop();
  node.flush();
  const std::string summary = summary_json(rsi, node, at_rest, camera.get());
  if (args.has("summary-json")) {
    std::ofstream out(args.get("summary-json"));
    out << summary << '\n';
    if (!out) throw InputError(args.get("summary-json") + ": cannot write the summary");
  }
  std::printf("vpf gateway summary: %s\n", summary.c_str());
  return at_rest ? kExitOk : kExitError;
}

}  // namespace
}  // namespace vpf::gateway

int main(int argc, char** argv) {
  return vpf::run_command("vpf gateway", [&] {
    vpf::CliArgs args("vpf gateway",
                      "The robot PC's bridge: answers KUKA RSI every cycle and speaks the vpf topics on DDS.\n"
                      "  vpf gateway --config gateway.yaml [--domain N] [--dds-profile NAME --dds-profiles FILE]");
    vpf::add_dds_options(args);
    vpf::gateway::add_options(args);
    if (!args.parse(argc, argv)) return vpf::kExitOk;
    return vpf::gateway::run(args);
  });
}
