// Recorder and replay throughput for camera frames, with zero loss, beside a raw write
// of the same bytes to the same disk in the same run (the physical limit here).
//
//   vpf_bench_recorder_throughput [--count N] [--dir DIR] [--domain D]
//
// 1. raw write: fwrite of N observation-sized blocks into DIR, then fflush + close.
// 2. the delivery baseline: N observations published here into a vpf CallbackReader in
//    another process that checks every sequence number, as fast as it takes them.
// 3. vpf record (another process) of the same stream, for none / lz4 / zstd, as a share
//    of 2 in the same run; every file is read back: messages 1..N in order.
// 2 and 3 run with one observation per sample and with vpf/observation_batch (8 a sample).
// 4. vpf replay --max-speed of the uncompressed file into a pull Reader here, with the
//    observations sent one by one and 8 to a sample.
// Frames are real renders of the training path, so compression ratios mean something.
// Each row of 2 and 3 also prints the cores that the publisher and the reading process
// used while the stream ran: where their sum reaches the machine's cores, the CPU is the bound.

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "pipeline/batch_writer.h"
#include "pipeline/cli_args.h"
#include "pipeline/clock.h"
#include "pipeline/command_main.h"
#include "pipeline/errors.h"
#include "pipeline/reader.h"
#include "pipeline/writer.h"
#include "recorder/mcap/mcap_info.h"
#include "recorder/mcap/mcap_reader.h"
#include "sim_publisher/env/sim_world.h"

namespace {

using namespace vpf;

std::vector<msg::Observation> render_frames(size_t count) {
  sim::SimConfig config;
  sim::SimWorld world(config);
  std::vector<msg::Observation> frames(count);
  world.begin_episode("train", +1, 1);
  for (size_t i = 0; i < count; ++i) {
    if (world.expert_done()) world.begin_episode("train", i % 2 ? -1 : +1, 1);
    world.observe(frames[i].pixels().data());
    world.apply(world.expert_step(true), true, 0.0);
  }
  return frames;
}

double raw_write_mb_s(const std::string& file, const std::vector<msg::Observation>& frames, uint32_t count) {
  const int64_t start_ns = steady_clock_ns();
  std::FILE* out = std::fopen(file.c_str(), "wb");
  if (!out) throw InputError("cannot write " + file);
  for (uint32_t i = 0; i < count; ++i) std::fwrite(&frames[i % frames.size()], sizeof(msg::Observation), 1, out);
  std::fflush(out);
  std::fclose(out);
  const double seconds = (steady_clock_ns() - start_ns) * 1e-9;
  std::filesystem::remove(file);
  return count * sizeof(msg::Observation) / seconds / 1e6;
}

pid_t spawn(const std::vector<std::string>& args) {
  pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// CPU time (user + system, all threads) a process has used so far, from /proc/PID/stat.
double cpu_seconds_of(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  // Fields after the command name, which is in parentheses and may hold spaces.
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string field;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && fields >> field; ++i) {
    if (i == 14) utime = std::stoull(field);
    if (i == 15) stime = std::stoull(field);
  }
  return double(utime + stime) / sysconf(_SC_CLK_TCK);
}

// What the two processes of a run used while the stream ran, in cores (CPU s per s):
// their sum against the machine's cores says whether the CPU is what bounds the rate.
struct CpuShare {
  double publisher_cores = 0, reader_cores = 0;
};

struct RecordRun {
  double obs_per_s = 0, mb_per_s = 0, ratio = 1;
  bool lossless = false;
  CpuShare cpu;
};

struct Published {
  double obs_per_s = 0;
  CpuShare cpu;
};

// Publishes `count` frames here, one per sample or 8 per sample (vpf/observation_batch),
// as fast as the reliable subscriber (process `reader`) takes them.
Published publish_frames(Participant& participant, bool batch, const std::vector<msg::Observation>& frames,
                         uint32_t count, pid_t reader) {
  auto publish = [&](auto& writer) {
    if (!writer.wait_for_readers(1, std::chrono::seconds(30))) throw InputError("the subscriber did not match");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    msg::Observation obs;
    const double publisher_cpu_s = cpu_seconds_of(getpid()), reader_cpu_s = cpu_seconds_of(reader);
    const int64_t start_ns = steady_clock_ns();
    for (uint32_t i = 0; i < count; ++i) {
      obs = frames[i % frames.size()];
      obs.key().step(i);
      writer.write(obs);
    }
    writer.wait_acknowledged(std::chrono::seconds(60));  // the subscriber has taken every sample
    const double seconds = (steady_clock_ns() - start_ns) * 1e-9;
    Published out;
    out.obs_per_s = count / seconds;
    out.cpu.publisher_cores = (cpu_seconds_of(getpid()) - publisher_cpu_s) / seconds;
    out.cpu.reader_cores = (cpu_seconds_of(reader) - reader_cpu_s) / seconds;
    return out;
  };
  if (batch) {
    ObservationBatchWriter writer(participant);
    return publish(writer);
  }
  Writer<msg::Observation> writer(participant);
  return publish(writer);
}

// The delivery baseline: the same stream into a bare vpf CallbackReader process that
// checks every sequence number (--role subscriber).
RecordRun delivery_run(const std::string& self, bool batch, const std::vector<msg::Observation>& frames, uint32_t count,
                       uint32_t domain) {
  Participant participant(DdsOptions{domain, "vpf_local", default_profiles_file(), "vpf bench", {}});
  const pid_t subscriber =
      spawn({self, "--role", "subscriber", "--count", std::to_string(count), "--domain", std::to_string(domain)});
  RecordRun run;
  const Published published = publish_frames(participant, batch, frames, count, subscriber);
  run.obs_per_s = published.obs_per_s, run.cpu = published.cpu;
  run.mb_per_s = run.obs_per_s * sizeof(msg::Observation) / 1e6;
  run.lossless = wait_exit(subscriber) == 0;
  return run;
}

int run_subscriber(uint32_t count, uint32_t domain) {
  Participant participant(DdsOptions{domain, "vpf_local", default_profiles_file(), "vpf bench", {}});
  std::atomic<uint32_t> received{0}, wrong{0};
  CallbackReader<msg::Observation> reader(participant, [&](msg::Observation& data, const SampleIdentity& id) {
    const uint32_t index = received.load();
    if (id.sequence_number != index + 1u || data.key().step() != index) wrong.fetch_add(1);
    received.store(index + 1);
  });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (received.load() < count && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  if (received.load() != count || wrong.load() != 0)
    std::fprintf(stderr, "subscriber: %u of %u, %u out of order\n", received.load(), count, wrong.load());
  return received.load() == count && wrong.load() == 0 ? 0 : 1;
}

RecordRun record_run(const std::string& bin, const std::string& file, const std::string& compression, bool batch,
                     bool foxglove, const std::vector<msg::Observation>& frames, uint32_t count, uint32_t domain) {
  Participant participant(DdsOptions{domain, "vpf_local", default_profiles_file(), "vpf bench", {}});
  // vpf/observation: the recorder reads its batch topic too and stores single observations.
  std::vector<std::string> command = {
      bin + "/vpf-record",    "-o",     file, "--topics", "vpf/observation", "--compression", compression, "--domain",
      std::to_string(domain), "--quiet"};
  if (!foxglove) command.push_back("--no-foxglove");
  const pid_t recorder = spawn(command);
  RecordRun run;
  const Published published = publish_frames(participant, batch, frames, count, recorder);
  run.obs_per_s = published.obs_per_s, run.cpu = published.cpu;
  kill(recorder, SIGINT);
  wait_exit(recorder);
  run.mb_per_s = run.obs_per_s * sizeof(msg::Observation) / 1e6;

  // One message per observation, sequence 1..N, batched or not.
  uint32_t expected = 1;
  bool in_order = true;
  mcap::McapReader reader(file);
  reader.for_each_message([&](const mcap::Message& m) {
    if (reader.channels().at(m.channel_id).topic != "vpf/observation") return;  // the Foxglove views
    if (m.sequence != expected && in_order)
      std::fprintf(stderr, "%s: message %u has sequence %u\n", file.c_str(), expected, m.sequence);
    in_order &= m.sequence == expected++;
  });
  run.lossless = in_order && expected == count + 1;
  if (expected != count + 1) std::fprintf(stderr, "%s: %u of %u messages\n", file.c_str(), expected - 1, count);
  const mcap::McapInfo info = mcap::info(file);
  if (info.chunk_compressed_bytes) run.ratio = double(info.chunk_uncompressed_bytes) / info.chunk_compressed_bytes;
  return run;
}

RecordRun replay_run(const std::string& bin, const std::string& file, const std::string& batch, uint32_t count,
                     uint32_t domain) {
  Participant participant(DdsOptions{domain, "vpf_local", default_profiles_file(), "vpf bench", {}});
  Reader<msg::Observation> reader(participant);
  const pid_t player = spawn(
      {bin + "/vpf-replay", file, "--max-speed", "--batch", batch, "--domain", std::to_string(domain), "--quiet"});
  uint32_t received = 0, expected_step = 0;
  bool in_order = true;
  int64_t first_ns = 0, last_ns = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (received < count && std::chrono::steady_clock::now() < deadline) {
    reader.take_each(
        [&](const Sample<msg::Observation>& s) {
          if (received == 0) first_ns = steady_clock_ns();
          last_ns = steady_clock_ns();
          in_order &= s.data.key().step() == expected_step++;
          ++received;
        },
        std::chrono::milliseconds(100));
  }
  wait_exit(player);
  if (received != count || !in_order)
    std::fprintf(stderr, "replay: received %u of %u, in order %d\n", received, count, in_order);
  RecordRun run;
  run.obs_per_s = (received - 1) / ((last_ns - first_ns) * 1e-9);
  run.mb_per_s = run.obs_per_s * sizeof(msg::Observation) / 1e6;
  run.lossless = in_order && received == count;
  return run;
}

std::string cpu_text(const CpuShare& cpu, const char* reader) {
  char text[160];
  std::snprintf(text, sizeof text, "cores: publisher %.2f + %s %.2f = %.2f of %ld", cpu.publisher_cores, reader,
                cpu.reader_cores, cpu.publisher_cores + cpu.reader_cores, sysconf(_SC_NPROCESSORS_ONLN));
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  return run_command("vpf_bench_recorder_throughput", [&] {
    CliArgs args("vpf_bench_recorder_throughput", "Recorder / replay throughput of camera frames, zero loss.");
    args.add_option("count", "N", "observations per run", "20000");
    args.add_option("dir", "DIR", "where the files go (the disk under test)", "/tmp");
    args.add_option("domain", "D", "first DDS domain id (uses D and D+1)", "205");
    args.add_option("role", "all|subscriber", "subscriber: the delivery baseline's reader (used internally)", "all");
    if (!args.parse(argc, argv)) return kExitOk;
    const uint32_t count = static_cast<uint32_t>(args.get_uint("count"));
    const std::string dir = args.get("dir");
    const uint32_t domain = static_cast<uint32_t>(args.get_uint("domain"));
    if (args.get("role") == "subscriber") return run_subscriber(count, domain);
    const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    const std::string bin = std::filesystem::path(self).parent_path().string();
    const auto frames = render_frames(600);
    const std::string base = dir + "/vpf_bench_" + std::to_string(getpid());

    std::printf("%u observations of %zu bytes (rendered camera frames), files in %s\n", count, sizeof(msg::Observation),
                dir.c_str());
    const double raw = raw_write_mb_s(base + "_raw.bin", frames, count);
    std::printf("%-50s %8.0f obs/s %7.1f MB/s\n", "raw fwrite of the same bytes", raw * 1e6 / sizeof(msg::Observation),
                raw);
    bool all_lossless = true;
    auto verdict = [&](const RecordRun& r) {
      all_lossless &= r.lossless;
      return r.lossless ? "lossless" : "LOST MESSAGES";
    };
    for (const bool batch : {false, true}) {
      const char* stream = batch ? "batches of 8" : "one per sample";
      const RecordRun delivered = delivery_run(self, batch, frames, count, domain);
      std::printf("%-50s %8.0f obs/s %7.1f MB/s  100%% of delivery  %s  %s\n",
                  (std::string("delivery to a CallbackReader, ") + stream).c_str(), delivered.obs_per_s,
                  delivered.mb_per_s, verdict(delivered), cpu_text(delivered.cpu, "reader").c_str());
      // The default (Foxglove views on) in every compression; without the views once, for their cost.
      for (const auto& [compression, foxglove] :
           std::vector<std::pair<std::string, bool>>{{"none", false}, {"none", true}, {"lz4", true}, {"zstd", true}}) {
        const std::string file = base + "_" + compression + ".mcap";
        const RecordRun r = record_run(bin, file, compression, batch, foxglove, frames, count, domain);
        const std::string views = foxglove ? "" : " --no-foxglove";
        std::printf("%-50s %8.0f obs/s %7.1f MB/s  %3.0f%% of delivery  %3.0f%% of raw  ratio %.2f  %s  %s\n",
                    ("vpf record, " + compression + views + ", " + stream).c_str(), r.obs_per_s, r.mb_per_s,
                    100 * r.obs_per_s / delivered.obs_per_s, 100 * r.mb_per_s / raw, r.ratio, verdict(r),
                    cpu_text(r.cpu, "recorder").c_str());
        if (compression == "none" && !foxglove && !batch) {
          for (const std::string replay_batch : {"off", "on"}) {
            const RecordRun p = replay_run(bin, file, replay_batch, count, domain + 1);
            std::printf("%-50s %8.0f obs/s %7.1f MB/s  %s\n",
                        ("vpf replay --max-speed --batch " + replay_batch).c_str(), p.obs_per_s, p.mb_per_s,
                        verdict(p));
          }
        }
        std::filesystem::remove(file);
      }
    }
    return all_lossless ? kExitOk : kExitError;
  });
}
