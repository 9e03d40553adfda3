// Observation delivery between two processes over DDS: samples/s with zero loss under
// RELIABLE, and one-way latency to the application, for vpf's readers (CallbackReader:
// delivery in Fast DDS's receive thread; Reader: pulled by the application; both with
// one observation per sample and with vpf/observation_batch), one and two reader
// processes, beside the baseline of a bare Fast DDS listener with the same QoS, Fast
// DDS's out-of-the-box reliable QoS, the opt-in data-sharing profile and a memcpy.
//
//   vpf_bench_observation_delivery [--count N] [--domain D]       (runs everything)
//   ... --role pair [--reader pull|callback|minimal] [--writer single|batch] [--readers 2]
//       [--profile stream|image_stream|baseline] [--rate-hz R]    (one measurement)
//   ... --role writer|reader                                      (one side, used internally)
//
// Every reader checks every sample: sequence numbers contiguous from 1, step == index,
// and every pixel byte against the pattern the writer drew. Any loss, duplicate or
// corruption makes the run exit 1 (the integration tests rely on this).

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include "pipeline/batch_writer.h"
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

bool pattern_ok(const msg::Observation& obs, uint32_t index) { return obs.pixels() == patterns()[index % kPatterns]; }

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

// Writes `count` observations, one per sample or OBSERVATION_BATCH_SIZE per sample.
template <class AnyWriter>
int write_all(AnyWriter& writer, uint32_t count, double rate_hz, uint32_t readers) {
  if (!writer.wait_for_readers(readers, std::chrono::seconds(30))) return 1;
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
  return 0;
}

int run_writer(uint32_t domain, const std::string& profile, bool batch, uint32_t count, double rate_hz,
               uint32_t readers) {
  Participant participant(bench_dds(domain));
  if (batch) {
    ObservationBatchWriter writer(participant);
    return write_all(writer, count, rate_hz, readers);
  }
  Writer<msg::Observation> writer(participant, writer_profile_for(profile));
  const int status = write_all(writer, count, rate_hz, readers);
  std::fprintf(stderr, "writer: %u samples, %llu writes found the history full\n", count,
               static_cast<unsigned long long>(writer.blocked_writes()));
  return status;
}

struct ReadResult {
  uint32_t received = 0;
  uint32_t bad = 0;   // payload not what the writer drew for its step, or a duplicate / reordering
  uint32_t lost = 0;  // sequence numbers never received
  double seconds = 0;
  std::vector<double> latency_us;  // writer's source stamp -> in the application's hands
};

// Checks each sample as it reaches the application, whichever reader delivered it.
class SampleChecker {
 public:
  explicit SampleChecker(uint32_t count) : count_(count) { result_.latency_us.reserve(count); }
  void check(const SampleIdentity& id, const msg::Observation& obs) {
    const uint32_t index = result_.received;
    const uint64_t expected_sequence = index + result_.lost + 1u;
    if (id.sequence_number > expected_sequence) result_.lost += id.sequence_number - expected_sequence;
    if (id.sequence_number < expected_sequence || obs.key().step() + 1u != id.sequence_number ||
        !pattern_ok(obs, obs.key().step()))
      ++result_.bad;
    last_ns_ = steady_clock_ns();
    if (index == 0) first_ns_ = last_ns_;
    result_.latency_us.push_back((wall_clock_ns() - id.source_stamp_ns) * 1e-3);
    received_.store(++result_.received);
  }
  uint32_t received() const { return received_.load(); }
  bool done() const { return received() >= count_; }
  // For readers that deliver in another thread: waits until all came, 3 s passed without
  // one (a lossy baseline never gets them all), or 120 s.
  void wait_until_done() const {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    uint32_t seen = 0;
    auto idle_since = std::chrono::steady_clock::now();
    while (!done() && std::chrono::steady_clock::now() < deadline &&
           (seen == 0 || std::chrono::steady_clock::now() - idle_since < std::chrono::seconds(3))) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      if (received() != seen) seen = received(), idle_since = std::chrono::steady_clock::now();
    }
  }
  ReadResult result() const {
    ReadResult r = result_;
    r.seconds = (last_ns_ - first_ns_) * 1e-9;
    return r;
  }

 private:
  uint32_t count_;
  ReadResult result_;
  std::atomic<uint32_t> received_{0};
  int64_t first_ns_ = 0, last_ns_ = 0;
};

void read_all(Reader<msg::Observation>& reader, SampleChecker& checker, int pause_ms) {
  std::this_thread::sleep_for(std::chrono::milliseconds(pause_ms));  // the ring and DDS history fill
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  auto idle_since = std::chrono::steady_clock::now();
  while (!checker.done() && std::chrono::steady_clock::now() < deadline &&
         (checker.received() == 0 || std::chrono::steady_clock::now() - idle_since < std::chrono::seconds(3))) {
    if (reader.take_each([&](const Sample<msg::Observation>& s) { checker.check(s.id, s.data); },
                         std::chrono::milliseconds(100)) > 0)
      idle_since = std::chrono::steady_clock::now();
  }
}

// Baseline: the least code Fast DDS needs to read the same stream. A listener takes in
// Fast DDS's own receive thread, in a loop, with the same QoS and checks.
class MinimalListener : public eprosima::fastdds::dds::DataReaderListener {
 public:
  explicit MinimalListener(SampleChecker& checker) : checker_(checker) {}
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&obs_, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      if (info.valid_data) checker_.check(identity_of(info), obs_);
  }

 private:
  SampleChecker& checker_;
  msg::Observation obs_;
};

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<size_t>(q * values.size()))];
}

enum class ReaderKind { pull, callback, minimal_listener };

// One measurement: who writes (one observation or a batch per sample), who reads.
struct PairRun {
  std::string profile = "stream";  // QoS profile pair (vpf_dds_profiles.xml)
  bool batch = false;              // the writer sends vpf/observation_batch
  ReaderKind reader = ReaderKind::pull;
  uint32_t readers = 1;  // 2: a second reader process checks the same stream
  uint32_t count = 0;
  double rate_hz = 0;  // 0: unthrottled
  int batch_us = 0;    // pull reader's wait after a wake-up
  int pause_ms = 0;    // pull reader takes nothing this long at first (back-pressure)
};

// This executable as a child: the writer, or a second reader.
pid_t spawn_role(const std::string& self, const char* role, uint32_t domain, const PairRun& run) {
  const std::string count_text = std::to_string(run.count), domain_text = std::to_string(domain),
                    rate_text = std::to_string(run.rate_hz), readers_text = std::to_string(run.readers);
  pid_t child = fork();
  if (child == 0) {
    execl(self.c_str(), self.c_str(), "--role", role, "--profile", run.profile.c_str(), "--count", count_text.c_str(),
          "--domain", domain_text.c_str(), "--rate-hz", rate_text.c_str(), "--readers", readers_text.c_str(),
          "--writer", run.batch ? "batch" : "single", static_cast<char*>(nullptr));
    _exit(127);
  }
  return child;
}

void reap_child(pid_t child, const char* what, ReadResult& result) {
  int status = 0;
  waitpid(child, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "the %s process failed\n", what);
    ++result.bad;
  }
}

// Runs the writer (and a second reader) as child processes and reads here. A failed
// child counts as a bad sample.
ReadResult run_pair(const std::string& self, uint32_t domain, const PairRun& run) {
  Participant participant(bench_dds(domain));
  SampleChecker checker(run.count);
  const std::string reader_profile = reader_profile_for(run.profile);
  auto read_with_writer = [&](auto&& read) {
    std::vector<pid_t> other_readers;
    for (uint32_t r = 1; r < run.readers; ++r) other_readers.push_back(spawn_role(self, "reader", domain, run));
    const pid_t writer = spawn_role(self, "writer", domain, run);
    read();
    ReadResult result = checker.result();
    reap_child(writer, "writer", result);
    for (pid_t r : other_readers) reap_child(r, "second reader", result);
    return result;
  };
  if (run.reader == ReaderKind::minimal_listener) {
    MinimalListener listener(checker);
    auto* reader = participant.subscriber()->create_datareader_with_profile(participant.topic<msg::Observation>(),
                                                                            reader_profile, &listener);
    ReadResult result = read_with_writer([&] { checker.wait_until_done(); });
    participant.subscriber()->delete_datareader(reader);
    return result;
  }
  if (run.reader == ReaderKind::callback) {
    CallbackReader<msg::Observation> reader(
        participant, [&](msg::Observation& data, const SampleIdentity& id) { checker.check(id, data); },
        reader_profile);
    return read_with_writer([&] { checker.wait_until_done(); });
  }
  Reader<msg::Observation> reader(participant, reader_profile);
  reader.set_batch_wait(std::chrono::microseconds(run.batch_us));
  return read_with_writer([&] { read_all(reader, checker, run.pause_ms); });
}

// A second reader process: a CallbackReader that checks everything and prints its figures.
int run_second_reader(uint32_t domain, const std::string& profile, uint32_t count) {
  Participant participant(bench_dds(domain));
  SampleChecker checker(count);
  CallbackReader<msg::Observation> reader(
      participant, [&](msg::Observation& data, const SampleIdentity& id) { checker.check(id, data); },
      reader_profile_for(profile));
  checker.wait_until_done();
  const ReadResult r = checker.result();
  std::fprintf(stderr, "second reader: %.0f obs/s, received %u/%u lost %u bad %u\n",
               r.seconds > 0 ? (r.received - 1) / r.seconds : 0.0, r.received, count, r.lost, r.bad);
  return r.received == count && r.lost == 0 && r.bad == 0 ? 0 : 1;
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
    args.add_option("role", "all|pair|writer|reader", "all: every measurement; pair: one profile", "all");
    args.add_option("readers", "N", "reader processes of a pair run (1 or 2)", "1");
    args.add_option("profile", "stream|image_stream|baseline", "QoS of a pair/writer run", "stream");
    args.add_option("batch-us", "US", "reader batch wait after each wake-up (pair runs)", "0");
    args.add_option("reader", "pull|callback|minimal",
                    "reader of a pair run: vpf's Reader<T>, CallbackReader<T>, or a bare Fast DDS listener", "pull");
    args.add_option("rate-hz", "R", "writer pacing (0: unthrottled)", "0");
    args.add_option("pause-ms", "MS", "the pull reader takes nothing for MS at first", "0");
    args.add_option("writer", "single|batch", "one observation per sample, or vpf/observation_batch", "single");
    if (!args.parse(argc, argv)) return kExitOk;
    PairRun one;
    one.count = static_cast<uint32_t>(args.get_uint("count"));
    one.profile = args.get("profile");
    one.rate_hz = args.get_double("rate-hz");
    one.readers = static_cast<uint32_t>(args.get_uint("readers"));
    one.batch = args.get("writer") == "batch";
    one.batch_us = static_cast<int>(args.get_uint("batch-us"));
    one.pause_ms = static_cast<int>(args.get_uint("pause-ms"));
    const std::string reader = args.get("reader");
    one.reader = reader == "minimal"    ? ReaderKind::minimal_listener
                 : reader == "callback" ? ReaderKind::callback
                                        : ReaderKind::pull;
    const uint32_t domain = static_cast<uint32_t>(args.get_uint("domain"));
    const std::string role = args.get("role");
    if (role == "writer") return run_writer(domain, one.profile, one.batch, one.count, one.rate_hz, one.readers);
    if (role == "reader") return run_second_reader(domain, one.profile, one.count);

    const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    auto rate = [](const ReadResult& r) { return r.seconds > 0 ? (r.received - 1) / r.seconds : 0.0; };
    auto report = [&](const char* name, const ReadResult& r, uint32_t n) {
      std::printf("%-44s %7.0f obs/s %6.1f MB/s  received %u/%u lost %u bad %u  latency p50 %.0f us p99 %.0f us\n",
                  name, rate(r), rate(r) * sizeof(msg::Observation) / 1e6, r.received, n, r.lost, r.bad,
                  percentile(r.latency_us, 0.5), percentile(r.latency_us, 0.99));
    };
    auto lossless = [](const ReadResult& r, uint32_t n) { return r.received == n && r.bad == 0 && r.lost == 0; };
    if (role == "pair") {
      const ReadResult r = run_pair(self, domain, one);
      report(one.profile.c_str(), r, one.count);
      return lossless(r, one.count) ? kExitOk : kExitError;
    }

    const uint32_t count = one.count;
    std::printf(
        "Observation (%zu bytes) between two processes, %u samples per run; latency = writer's\n"
        "source stamp to the sample in the application's hands\n",
        sizeof(msg::Observation), count);
    const double copy = memcpy_rate(count * 10);
    std::printf("%-44s %7.0f obs/s %6.1f MB/s\n", "memcpy of the same bytes", copy,
                copy * sizeof(msg::Observation) / 1e6);
    struct Row {
      const char* name;
      PairRun run;
      bool must_be_lossless;
      ReadResult result;
    };
    const uint32_t paced = std::min<uint32_t>(count, 10000);
    std::vector<Row> rows = {
        {"Fast DDS listener, stream QoS (baseline)",
         {"stream", false, ReaderKind::minimal_listener, 1, count},
         true,
         {}},
        {"out-of-the-box reliable QoS", {"baseline", false, ReaderKind::pull, 1, count}, false, {}},
        {"vpf CallbackReader", {"stream", false, ReaderKind::callback, 1, count}, true, {}},
        {"vpf Reader (pull)", {"stream", false, ReaderKind::pull, 1, count}, true, {}},
        {"vpf CallbackReader, two reader processes", {"stream", false, ReaderKind::callback, 2, count}, true, {}},
        {"vpf batches of 8, CallbackReader", {"stream", true, ReaderKind::callback, 1, count * 4}, true, {}},
        {"vpf batches of 8, Reader (pull)", {"stream", true, ReaderKind::pull, 1, count * 4}, true, {}},
        {"opt-in image_stream (data-sharing), pull", {"image_stream", false, ReaderKind::pull, 1, count}, false, {}},
        {"Fast DDS listener, paced 1 kHz (baseline)",
         {"stream", false, ReaderKind::minimal_listener, 1, paced, 1000},
         true,
         {}},
        {"vpf CallbackReader, paced 1 kHz", {"stream", false, ReaderKind::callback, 1, paced, 1000}, true, {}},
        {"vpf Reader (pull), paced 1 kHz", {"stream", false, ReaderKind::pull, 1, paced, 1000}, true, {}},
    };
    bool all_lossless = true;
    for (Row& row : rows) {
      row.result = run_pair(self, domain, row.run);
      report(row.name, row.result, row.run.count);
      if (row.must_be_lossless) all_lossless &= lossless(row.result, row.run.count);
    }
    const double baseline = std::max(rate(rows[0].result), 1.0);
    std::printf(
        "of the Fast DDS listener: CallbackReader %.2fx, pull Reader %.2fx, two readers %.2fx, "
        "batches %.2fx (callback) / %.2fx (pull)\n",
        rate(rows[2].result) / baseline, rate(rows[3].result) / baseline, rate(rows[4].result) / baseline,
        rate(rows[5].result) / baseline, rate(rows[6].result) / baseline);
    // The out-of-the-box and data-sharing rows are references: their losses are reported, not failed on.
    return all_lossless ? kExitOk : kExitError;
  });
}
