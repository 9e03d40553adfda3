// vpf monitor: a live terminal view of every vpf topic, or one JSON summary.
#include <unistd.h>

#include <cstdio>
#include <thread>

#include "monitor/monitor.h"
#include "pipeline/cli_args.h"
#include "pipeline/clock.h"
#include "pipeline/command_main.h"
#include "pipeline/errors.h"
#include "pipeline/stop.h"

int main(int argc, char** argv) {
  return vpf::run_command("vpf monitor", [&] {
    vpf::CliArgs args("vpf monitor",
                      "Watch every vpf topic: rate, count, lost samples (sequence gaps per writer),\n"
                      "last env/episode/step, reward and distance to the path.");
    vpf::add_dds_options(args);
    args.add_option("duration", "S", "stop after S seconds (0: until Ctrl-C)", "0");
    args.add_option("interval", "S", "refresh period of the live view", "1");
    args.add_option("episodes", "N", "stop once N episodes have ended (0: no limit)", "0");
    args.add_switch("json", "print one JSON summary at the end instead of the live view");
    args.add_option("json-out", "FILE", "also write the JSON summary to FILE at the end");
    args.add_switch("reliable", "read training streams reliably (lossless; may slow down writers)");
    if (!args.parse(argc, argv)) return vpf::kExitOk;
    const double duration_s = args.get_double("duration");
    const double interval_s = args.get_double("interval");
    if (duration_s < 0 || interval_s <= 0) throw vpf::UsageError("--duration must be >= 0 and --interval > 0");
    const bool json = args.get_switch("json");

    vpf::install_stop_signals();
    vpf::Participant participant(vpf::dds_options_from(args, "vpf monitor"));
    vpf::monitor::Monitor monitor(participant, args.get_switch("reliable"));

    const bool live_tty = !json && isatty(STDOUT_FILENO);
    const int64_t start_ns = vpf::steady_clock_ns();
    auto elapsed_s = [&] { return (vpf::steady_clock_ns() - start_ns) * 1e-9; };
    double next_refresh_s = interval_s;
    const uint64_t episodes_to_watch = args.get_uint("episodes");
    while (!vpf::stop_requested() && (duration_s == 0 || elapsed_s() < duration_s)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (episodes_to_watch && monitor.episodes().ended >= episodes_to_watch) {
        std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the end marker can overtake stream samples
        break;
      }
      if (json || elapsed_s() < next_refresh_s) continue;
      next_refresh_s += interval_s;
      auto table =
          vpf::monitor::render_table(monitor.snapshot(vpf::steady_clock_ns()), monitor.episodes(), elapsed_s());
      std::fputs(live_tty ? ("\033[H\033[2J" + table).c_str() : (table + "\n").c_str(), stdout);
      std::fflush(stdout);
    }
    monitor.stop();
    const auto topics = monitor.snapshot(vpf::steady_clock_ns());
    const std::string json_text =
        vpf::monitor::render_json(topics, monitor.episodes(), elapsed_s(), participant.options().domain_id);
    if (args.has("json-out")) {
      std::FILE* file = std::fopen(args.get("json-out").c_str(), "w");
      if (!file || std::fputs(json_text.c_str(), file) < 0 || std::fclose(file) != 0)
        throw vpf::InputError("--json-out: cannot write '" + args.get("json-out") + "'");
    }
    if (json) {
      std::fputs(json_text.c_str(), stdout);
    } else {
      std::fputs(vpf::monitor::render_table(topics, monitor.episodes(), elapsed_s()).c_str(), stdout);
    }
    return vpf::kExitOk;
  });
}
