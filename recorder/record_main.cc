// vpf record: subscribe to vpf topics and write every sample to MCAP (record_session.h).
#include <malloc.h>

#include <csignal>
#include <cstdio>

#include "pipeline/cli_args.h"
#include "pipeline/command_main.h"
#include "pipeline/errors.h"
#include "pipeline/stop.h"
#include "pipeline/version.h"
#include "recorder/record_session.h"
#include "recorder/recorder_cli.h"

// Every message is a heap buffer (12 KB for an image) allocated in the DDS receive thread
// and freed by the file writer thread. glibc hands the top of a heap back to the kernel
// once 128 KB there are free, so at full rate the recorder faulted the same pages in
// again and again: keeping freed memory (up to 256 MB, about the queue's worth) raised
// vpf record from 54-68 % to ~90 % of the delivery rate (bench/recorder_throughput.cc).
void keep_freed_heap_memory() {
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_TOP_PAD, 16 << 20);
}

int main(int argc, char** argv) {
  using namespace vpf;
  keep_freed_heap_memory();
  return run_command("vpf record", [&] {
    CliArgs args("vpf record",
                 "Record vpf topics to an MCAP file: raw CDR bytes, log/publish time and sequence per message.\n"
                 "  vpf record -o RUN.mcap [--topics a,b | --all] [--compression none|lz4|zstd]\n"
                 "             [--split-size BYTES | --split-duration S] [--no-foxglove]\n"
                 "Each observation is also written as Foxglove's RawImage and FrameTransform (open the file in\n"
                 "Foxglove to see the camera and the TCP's path).");
    add_dds_options(args);
    args.add_option("output,o", "RUN.mcap", "output file (required)");
    args.add_option("topics", "a,b", "topics to record (default: every vpf topic)");
    args.add_switch("all", "record every vpf topic (the default)");
    args.add_option("compression", "none|lz4|zstd", "chunk compression", "none");
    args.add_option("split-size", "BYTES", "start a new file after this many bytes (0: never)", "0");
    args.add_option("split-duration", "S", "start a new file after this many seconds (0: never)", "0");
    args.add_option("flush-interval", "S", "write chunks at least this often: a killed recorder loses at most this",
                    "0.5");
    args.add_option("duration", "S", "stop after S seconds (0: until Ctrl-C or a stop command)", "0");
    args.add_switch("foxglove",
                    "also write each observation as Foxglove's camera image and TCP transform "
                    "(foxglove/envN/camera, foxglove/envN/tf; the default)");
    args.add_switch("no-foxglove", "only the vpf topics, as received");
    args.add_switch("quiet", "no summary line");
    args.set_exclusive({"topics", "all"});
    args.set_exclusive({"foxglove", "no-foxglove"});
    if (!args.parse(argc, argv)) return kExitOk;

    recorder::RecordOptions options;
    options.output_file = args.get("output");
    if (options.output_file.empty()) throw UsageError("an output file is required: -o RUN.mcap");
    options.topics = recorder::parse_topic_list(args.get("topics"));
    try {
      options.compression = mcap::compression_from_name(args.get("compression"));
    } catch (const std::exception&) {
      throw UsageError("option '--compression' must be none, lz4 or zstd; got '" + args.get("compression") + "'");
    }
    options.split_size_bytes = args.get_uint("split-size");
    options.split_duration_s = args.get_double("split-duration");
    options.flush_interval_s = args.get_double("flush-interval");
    options.duration_s = args.get_double("duration");
    if (options.flush_interval_s <= 0 || options.split_duration_s < 0 || options.duration_s < 0)
      throw UsageError("--flush-interval must be > 0; --split-duration and --duration >= 0");
    options.foxglove = !args.get_switch("no-foxglove");
    options.quiet = args.get_switch("quiet");

    install_stop_signals();
    // A file-size limit (ulimit -f) should end the recording with an error, not a signal.
    std::signal(SIGXFSZ, SIG_IGN);
    Participant participant(dds_options_from(args, "vpf record"));
    options.metadata = {{"vpf_version", vpf_version()},
                        {"git_revision", vpf_git_revision()},
                        {"command_line", recorder::joined_command_line(argc, argv)},
                        {"dds_domain", std::to_string(participant.options().domain_id)},
                        {"dds_profile", participant.options().participant_profile},
                        {"compression", args.get("compression")},
                        {"flush_interval_s", args.get("flush-interval")},
                        {"topics", args.has("topics") ? args.get("topics") : "all"},
                        {"foxglove_channels", options.foxglove ? "yes" : "no"}};
    if (!options.quiet)
      std::fprintf(stderr, "vpf record: recording %zu topic(s) on domain %u into %s\n", options.topics.size(),
                   participant.options().domain_id, options.output_file.c_str());
    const recorder::RecordSummary summary = recorder::record(options, participant);
    if (!options.quiet) {
      std::printf("vpf record summary: %llu messages, %.1f MB in", static_cast<unsigned long long>(summary.messages),
                  summary.bytes / 1e6);
      for (const auto& f : summary.files) std::printf(" %s", f.c_str());
      std::printf("\n");
      for (const auto& [topic, count] : summary.messages_per_topic)
        if (count) std::printf("  %-22s %llu\n", topic.c_str(), static_cast<unsigned long long>(count));
    }
    return kExitOk;
  });
}
