// vpf replay: publish a recording back onto DDS (replay_session.h).
#include <cstdio>

#include "pipeline/cli_args.h"
#include "pipeline/command_main.h"
#include "pipeline/errors.h"
#include "pipeline/stop.h"
#include "recorder/recorder_cli.h"
#include "recorder/replay_session.h"

int main(int argc, char** argv) {
  using namespace vpf;
  return run_command("vpf replay", [&] {
    CliArgs args("vpf replay",
                 "Publish the messages of an MCAP recording on their topics, byte for byte, in recorded order.\n"
                 "  vpf replay RUN.mcap [--rate R | --max-speed] [--batch auto|on|off] [--loop] [--topics a,b]\n"
                 "             [--episode N]"
                 " [--start S --end S]");
    args.allow_positionals("RUN.mcap", 1, 1);
    add_dds_options(args);
    args.add_option("rate", "R", "playback speed relative to the recording", "1");
    args.add_switch("max-speed", "as fast as reliable readers take them (lossless)");
    args.add_option("batch", "auto|on|off",
                    "send observations 8 to a sample on vpf/observation_batch (vpf's readers take both); "
                    "auto: on with --max-speed",
                    "auto");
    args.add_switch("loop", "start again at the end");
    args.add_option("topics", "a,b", "only these topics (default: all in the file)");
    args.add_option("episode", "N", "only messages of episode N");
    args.add_option("start", "S", "skip the first S seconds of the recording", "0");
    args.add_option("end", "S", "stop S seconds after the recording's start (default: its end)");
    args.add_option("wait-subscribers", "N", "wait for N subscribers before the first message", "1");
    args.add_option("wait-timeout", "S", "how long to wait for them", "30");
    args.add_switch("quiet", "no summary line");
    if (!args.parse(argc, argv)) return kExitOk;

    recorder::ReplayOptions options;
    options.file = args.positionals().front();
    options.topics = recorder::split_list(args.get("topics"));
    options.rate = args.get_double("rate");
    if (!(options.rate > 0)) throw UsageError("option '--rate' must be > 0");
    options.max_speed = args.get_switch("max-speed");
    options.loop = args.get_switch("loop");
    const std::string batch = args.get("batch");
    if (batch != "auto" && batch != "on" && batch != "off")
      throw UsageError("option '--batch' must be auto, on or off, got '" + batch + "'");
    options.batch_observations = batch == "on" || (batch == "auto" && options.max_speed);
    if (args.has("episode")) options.episode = static_cast<uint32_t>(args.get_uint("episode"));
    options.start_s = args.get_double("start");
    if (args.has("end")) options.end_s = args.get_double("end");
    if (options.start_s < 0 || (args.has("end") && options.end_s < options.start_s))
      throw UsageError("need 0 <= --start <= --end");
    options.wait_subscribers = static_cast<uint32_t>(args.get_uint("wait-subscribers"));
    options.wait_timeout_s = args.get_double("wait-timeout");
    options.quiet = args.get_switch("quiet");

    install_stop_signals();
    Participant participant(dds_options_from(args, "vpf replay"));
    const recorder::ReplaySummary summary = recorder::replay(options, participant);
    if (!options.quiet) {
      std::printf("vpf replay summary: %llu messages in %.2f s (%.0f msg/s), %u pass(es)\n",
                  static_cast<unsigned long long>(summary.messages), summary.wall_s,
                  summary.wall_s > 0 ? summary.messages / summary.wall_s : 0.0, summary.loops);
      for (const auto& [topic, count] : summary.messages_per_topic)
        if (count) std::printf("  %-22s %llu\n", topic.c_str(), static_cast<unsigned long long>(count));
    }
    return kExitOk;
  });
}
