// vpf rsi-emulator: the project's KUKA controller emulator as a program, for a dry run of the
// gateway on the robot PC before the real controller talks to it (docs/gateway.md).
#include <cmath>
#include <csignal>
#include <cstdio>
#include <sstream>
#include <thread>

#include "pipeline/cli_args.h"
#include "pipeline/command_main.h"
#include "pipeline/errors.h"
#include "pipeline/stop.h"
#include "robot_gateway/rsi/rsi_emulator.h"

namespace {

// "X,Y,Z,A,B,C" in mm and degrees.
vpf::gateway::CartesianPose parse_pose(const std::string& text) {
  std::istringstream in(text);
  double v[6];
  char comma = ',';
  for (int i = 0; i < 6; ++i)
    if (!(in >> v[i]) || (i < 5 && !(in >> comma && comma == ','))) {
      throw vpf::UsageError("option '--start' must be X,Y,Z,A,B,C (mm, degrees), got '" + text + "'");
    }
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace vpf;
  return run_command("vpf rsi-emulator", [&] {
    CliArgs args("vpf rsi-emulator",
                 "A simulated KUKA controller speaking RSI over UDP, to dry-run `vpf gateway` without a robot.\n"
                 "  vpf gateway --config gateway.yaml &  vpf rsi-emulator --port 49152 --start 500,0,800,0,90,0\n"
                 "Start the gateway first: like the controller, the emulator stops when replies do not come.\n"
                 "Sends <Rob> every cycle, applies on-time RKorr corrections to a simulated arm (RSol after\n"
                 "--correction-delay-cycles, RIst behind it by --servo-tau-ms), stops after\n"
                 "--timeout-cycles cycles without a reply (as RSI does) or on Ctrl-C, then prints what it saw.");
    args.add_option("host", "IPV4", "where the gateway listens", "127.0.0.1");
    args.add_option("port", "P", "the gateway's RSI port", "49152");
    args.add_option("cycle-ms", "MS", "RSI cycle: 4 (IPO_FAST) or 12 (IPO)", "4");
    args.add_option("start", "X,Y,Z,A,B,C", "the TCP at the start, mm and degrees (base frame)", "500,0,800,0,90,0");
    args.add_option("seconds", "S", "run at most this long", "3600");
    args.add_option("timeout-cycles", "N", "consecutive missed replies before the RSI stop", "100");
    // The arm's defaults are the KR 6 cell's (robot_gateway/rsi/kr6_cell.h), as vpf sim's kr6-rsi.
    const gateway::CellParameters& cell = gateway::kKr6RsiSettle;
    args.add_option("servo-tau-ms", "MS", "the measured TCP (RIst) behind the set-point (RSol), first order; 0 = none",
                    std::to_string(static_cast<int>(std::lround(cell.servo_tau_s * 1e3))));
    args.add_option("correction-delay-cycles", "N",
                    "cycles from a reply to its correction in RSol (KR C4 at 4 ms: 2; 0 or 1 = the next cycle)",
                    std::to_string(cell.correction_delay_cycles));
    if (!args.parse(argc, argv)) return kExitOk;
    gateway::EmulatorConfig c;
    c.gateway_host = args.get("host");
    const int64_t port = args.get_int("port");
    if (port < 1 || port > 65535) throw UsageError("option '--port' must be 1..65535, got '" + args.get("port") + "'");
    c.port = static_cast<std::uint16_t>(port);
    const double cycle_ms = args.get_double("cycle-ms");
    if (cycle_ms != 4 && cycle_ms != 12)
      throw UsageError("option '--cycle-ms' must be 4 or 12, got '" + args.get("cycle-ms") + "'");
    c.cycle_s = cycle_ms * 1e-3;
    c.start_tcp = parse_pose(args.get("start"));
    const double seconds = args.get_double("seconds");
    if (!(seconds > 0 && seconds <= 86400 * 7)) throw UsageError("option '--seconds' must be in (0, 604800]");
    const int64_t timeout = args.get_int("timeout-cycles");
    if (timeout < 1 || timeout > 1000000) throw UsageError("option '--timeout-cycles' must be 1..1000000");
    c.timeout_cycles = static_cast<int>(timeout);
    const double tau_ms = args.get_double("servo-tau-ms");
    if (!(tau_ms >= 0 && tau_ms <= 500))
      throw UsageError("option '--servo-tau-ms' must be in [0, 500], got '" + args.get("servo-tau-ms") + "'");
    c.servo_tau_s = tau_ms * 1e-3;
    const int64_t delay = args.get_int("correction-delay-cycles");
    if (delay < 0 || delay > 50)
      throw UsageError("option '--correction-delay-cycles' must be 0..50, got '" + args.get("correction-delay-cycles") +
                       "'");
    c.correction_delay_cycles = static_cast<int>(delay);
    install_stop_signals();
    gateway::RsiEmulator emulator(c);
    std::thread watcher([&] {  // Ctrl-C / SIGTERM end the run within a cycle
      while (!stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
      emulator.stop();
    });
    std::fprintf(stderr, "vpf rsi-emulator: sending <Rob> to %s:%u every %g ms\n", c.gateway_host.c_str(), c.port,
                 cycle_ms);
    gateway::EmulatorStats s;
    try {
      s = emulator.run(static_cast<std::uint64_t>(seconds / c.cycle_s));
    } catch (const std::runtime_error& e) {
      request_stop();
      watcher.join();
      throw InputError(std::string("vpf rsi-emulator: ") + e.what());
    }
    request_stop();
    watcher.join();
    const gateway::CartesianPose& t = emulator.tcp();
    std::printf(
        "vpf rsi-emulator: %llu cycles, %llu replies on time, %llu late, %llu wrong IPOC, %llu unparsable%s\n"
        "  TCP now X %.2f Y %.2f Z %.2f mm, A %.2f B %.2f C %.2f deg; reply latency p50 %.0f us, p99 %.0f us\n",
        static_cast<unsigned long long>(s.cycles), static_cast<unsigned long long>(s.replies),
        static_cast<unsigned long long>(s.late), static_cast<unsigned long long>(s.wrong_ipoc),
        static_cast<unsigned long long>(s.bad_replies), s.stopped_by_timeout ? " (RSI timeout stop)" : "", t.x_mm,
        t.y_mm, t.z_mm, t.a_deg, t.b_deg, t.c_deg, s.latency_p50_us, s.latency_p99_us);
    return s.wrong_ipoc == 0 && s.bad_replies == 0 ? kExitOk : kExitError;
  });
}
