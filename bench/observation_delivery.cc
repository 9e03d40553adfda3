// Observation delivery between two processes over DDS: samples/s with zero loss under
// RELIABLE, and one-way latency: vpf's stream QoS (what vpf/observation uses; tuned
// shared-memory transport), with and without reader batching, and the opt-in
// data-sharing image_stream QoS, beside Fast DDS's out-of-the-box reliable QoS and a
// plain memcpy of the same bytes.
//
//   vpf_bench_observation_delivery [--count N] [--domain D]       (runs everything)
//   ... --role writer|reader --profile stream|baseline            (one side, used internally)
//
// The reader checks every sample: sequence numbers contiguous from 1, step == index,
// and every pixel byte against the pattern the writer drew. Any loss, duplicate or
// corruption makes the run exit 1 (the integration test relies on this).

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "pipeline/cli_args.h"
#include "pipeline/clock.h"
#include "pipeline/command_main.h"
#include "pipeline/reader.h"
#include "pipeline/writer.h"

namespace {

using namespace vpf;

// Each sample's pixels are one of kPatterns precomputed frames, chosen by its index, so
// drawing and checking cost a memcpy / memcmp and the benchmark measures DDS, not us.
constexpr uint32_t kPatterns = 61;  // prime: neighbouring samples never share a frame

const std::vector<std::array<uint8_t, 12288>>& patterns() {
  static const auto frames = [] {
    std::vector<std::array<uint8_t, 12288>> f(kPatterns);
    for (uint32_t p = 0; p < kPatterns; ++p)
      for (size_t b = 0; b < f[p].size(); ++b) f[p][b] = static_cast<uint8_t>(p * 131u + b * 7u + (b >> 8));
    return f;
  }();
  return frames;
}

void draw_pattern(msg::Observation& obs, uint32_t index) { obs.pixels() = patterns()[index % kPatterns]; }

bool pattern_ok(const msg::Observation& obs, uint32_t index) {
  return obs.pixels() == patterns()[index % kPatterns];
}

DdsOptions bench_dds(uint32_t domain) {
  DdsOptions options;
  options.domain_id = domain;
  options.profiles_file = default_profiles_file();
  options.participant_name = "vpf bench";
  return options;
}

// Profile names in vpf_dds_profiles.xml: stream, baseline, stream_datasharing.
std::string writer_profile_for(const std::string& p) { return "vpf_" + p + "_writer"; }
std::string reader_profile_for(const std::string& p) { return "vpf_" + p + "_reader"; }

int run_writer(uint32_t domain, const std::string& profile, uint32_t count, double rate_hz) {
  Participant participant(bench_dds(domain));
  Writer<msg::Observation> writer(participant, writer_profile_for(profile));
  if (!writer.wait_for_readers(1, std::chrono::seconds(30))) return 1;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // let the reader match us too
  msg::Observation obs;
  const int64_t start_ns = steady_clock_ns();
  for (uint32_t i = 0; i < count; ++i) {
    obs.key().step(i);
    draw_pattern(obs, i);
    if (rate_hz > 0) {  // sleep, not spin: on 2 cores a spinning writer starves the reader
      const int64_t due_ns = start_ns + static_cast<int64_t>(i * 1e9 / rate_hz);
      std::this_thread::sleep_for(std::chrono::nanoseconds(due_ns - steady_clock_ns()));
    }
    if (!writer.write(obs)) return 1;
  }
  writer.wait_acknowledged(std::chrono::seconds(30));
  std::fprintf(stderr, "writer: %u samples, %llu writes found the history full\n", count,
               static_cast<unsigned long long>(writer.blocked_writes()));
  return 0;
}

struct ReadResult {
  uint32_t received = 0;
  uint32_t bad = 0;       // payload not what the writer drew for its step, or a duplicate / reordering
  uint32_t lost = 0;      // sequence numbers never received
  double seconds = 0;
  std::vector<double> latency_us;
};

ReadResult read_all(Reader<msg::Observation>& reader, uint32_t count) {
  ReadResult result;
  result.latency_us.reserve(count);
  int64_t first_ns = 0, last_ns = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  // A lossy baseline never reaches `count`: stop 3 s after the last sample.
  auto idle_since = std::chrono::steady_clock::now();
  while (result.received < count && std::chrono::steady_clock::now() < deadline &&
         (result.received == 0 || std::chrono::steady_clock::now() - idle_since < std::chrono::seconds(3))) {
    reader.take_each(
        [&](const Sample<msg::Observation>& s) {
          const uint32_t index = result.received;
          const uint64_t expected_sequence = index + result.lost + 1u;
          if (s.id.sequence_number > expected_sequence) result.lost += s.id.sequence_number - expected_sequence;
          if (s.id.sequence_number < expected_sequence || s.data.key().step() + 1u != s.id.sequence_number ||
              !pattern_ok(s.data, s.data.key().step()))
            ++result.bad;
          if (index == 0) first_ns = steady_clock_ns();
          last_ns = steady_clock_ns();
          result.latency_us.push_back((s.id.reception_stamp_ns - s.id.source_stamp_ns) * 1e-3);
          ++result.received;
          idle_since = std::chrono::steady_clock::now();
        },
        std::chrono::milliseconds(100));
  }
  result.seconds = (last_ns - first_ns) * 1e-9;
  return result;
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<size_t>(q * values.size()))];
}

// Runs the writer as a child process (this executable, --role writer) and reads here.
ReadResult run_pair(const std::string& self, uint32_t domain, const std::string& profile, uint32_t count,
                    double rate_hz, int batch_us = 0) {
  Participant participant(bench_dds(domain));
  Reader<msg::Observation> reader(participant, reader_profile_for(profile));
  reader.set_batch_wait(std::chrono::microseconds(batch_us));
  const std::string count_text = std::to_string(count), domain_text = std::to_string(domain),
                    rate_text = std::to_string(rate_hz);
  pid_t child = fork();
  if (child == 0) {
    execl(self.c_str(), self.c_str(), "--role", "writer", "--profile", profile.c_str(), "--count", count_text.c_str(),
          "--domain", domain_text.c_str(), "--rate-hz", rate_text.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  ReadResult result = read_all(reader, count);
  int status = 0;
  waitpid(child, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "the writer process failed\n");
    ++result.bad;
  }
  return result;
}

double memcpy_rate(uint32_t count) {
  msg::Observation source, target;
  draw_pattern(source, 1);
  const int64_t start_ns = steady_clock_ns();
  for (uint32_t i = 0; i < count; ++i) {
    source.key().step(i);
    std::memcpy(target.pixels().data(), source.pixels().data(), target.pixels().size());
    asm volatile("" : : "r"(&target) : "memory");  // keep the copy
  }
  return count / ((steady_clock_ns() - start_ns) * 1e-9);
}

}  // namespace

int main(int argc, char** argv) {
  return run_command("vpf_bench_observation_delivery", [&] {
    CliArgs args("vpf_bench_observation_delivery", "Observation delivery between two processes over DDS.");
    args.add_option("count", "N", "observations per run", "50000");
    args.add_option("domain", "D", "DDS domain id", "200");
    args.add_option("role", "all|pair|writer", "all: every measurement; pair: one profile", "all");
    args.add_option("profile", "stream|image_stream|baseline", "QoS of a pair/writer run", "stream");
    args.add_option("batch-us", "US", "reader batch wait after each wake-up (pair runs)", "0");
    args.add_option("rate-hz", "R", "writer pacing (0: unthrottled)", "0");
    if (!args.parse(argc, argv)) return kExitOk;
    const uint32_t count = static_cast<uint32_t>(args.get_uint("count"));
    const uint32_t domain = static_cast<uint32_t>(args.get_uint("domain"));
    const std::string role = args.get("role"), profile = args.get("profile");
    const double rate_hz = args.get_double("rate-hz");
    if (role == "writer") return run_writer(domain, profile, count, rate_hz);

    const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    auto report = [](const char* name, const ReadResult& r, uint32_t n) {
      std::printf("%-36s %7.0f obs/s %6.1f MB/s  received %u/%u lost %u bad %u  latency p50 %.0f us p99 %.0f us\n",
                  name, r.seconds > 0 ? (r.received - 1) / r.seconds : 0.0,
                  r.seconds > 0 ? (r.received - 1) * sizeof(msg::Observation) / r.seconds / 1e6 : 0.0, r.received, n,
                  r.lost, r.bad, percentile(r.latency_us, 0.5), percentile(r.latency_us, 0.99));
    };
    if (role == "pair") {
      ReadResult r = run_pair(self, domain, profile, count, rate_hz, static_cast<int>(args.get_uint("batch-us")));
      report(profile.c_str(), r, count);
      return r.received == count && r.bad == 0 && r.lost == 0 ? kExitOk : kExitError;
    }
    std::printf("Observation (%zu bytes) between two processes, %u samples per run\n", sizeof(msg::Observation), count);
    const double copy = memcpy_rate(count * 10);
    std::printf("%-36s %7.0f obs/s %6.1f MB/s\n", "memcpy of the same bytes", copy, copy * sizeof(msg::Observation) / 1e6);
    ReadResult base = run_pair(self, domain, "baseline", count, 0);
    report("out-of-the-box reliable QoS", base, count);
    ReadResult stream = run_pair(self, domain, "stream", count, 0);
    report("vpf stream QoS (SHM transport)", stream, count);
    ReadResult batched = run_pair(self, domain, "stream", count, 0, 200);
    report("vpf stream QoS, reader batch 200 us", batched, count);
    ReadResult sharing = run_pair(self, domain, "image_stream", count, 0);
    report("opt-in image_stream (data-sharing)", sharing, count);
    const uint32_t paced_count = std::min<uint32_t>(count, 10000);
    ReadResult paced = run_pair(self, domain, "stream", paced_count, 1000);
    report("vpf stream QoS, paced 1 kHz", paced, paced_count);
    auto rate = [](const ReadResult& r) { return r.seconds > 0 ? (r.received - 1) / r.seconds : 0.0; };
    std::printf("vpf stream / out-of-the-box: %.2fx (batched %.2fx); vpf stream / memcpy: %.4f\n",
                rate(stream) / std::max(rate(base), 1.0), rate(batched) / std::max(rate(base), 1.0),
                rate(stream) / copy);
    // The out-of-the-box QoS is only the baseline: its losses are reported, not failed on.
    const bool lossless = stream.bad + stream.lost + batched.bad + batched.lost + paced.bad + paced.lost == 0 &&
                          stream.received == count && batched.received == count && paced.received == paced_count;
    return lossless ? kExitOk : kExitError;
  });
}
