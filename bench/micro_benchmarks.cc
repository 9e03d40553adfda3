// Micro-benchmarks (Google Benchmark) of the hot inner parts, each beside a baseline run
// in the same process, so a ratio is visible even on a loaded machine:
//   - one simulation env step (IK + Bullet + reward + camera render) and one render alone,
//     in the default training world (train path, ideal realism, camera-frame actions);
//   - McapWriter writing a file of observation-sized messages, per compression, beside a
//     memcpy of the same bytes;
//   - the MCAP CRC-32 (now zlib underneath: what the wrapper costs) beside zlib's crc32().
//
//   vpf_bench_micro [--benchmark_min_time=0.2] [--benchmark_filter=REGEX]

#include <benchmark/benchmark.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "recorder/mcap/crc32.h"
#include "recorder/mcap/mcap_writer.h"
#include "sim_publisher/env/sim_world.h"

namespace {

using namespace vpf;

constexpr size_t kPixelBytes = 64 * 64 * 3;
constexpr size_t kObservationBytes = 12344;                       // one CDR vpf::msg::Observation sample
constexpr size_t kHeaderBytes = kObservationBytes - kPixelBytes;  // key, stamp, tcp (+ encapsulation)
constexpr size_t kStepOffsetBytes = 12;  // key.step, after the CDR encapsulation, env_id and episode
// ~12.6 MB: three full 4 MB chunks and a partial one. Every message is its own render along
// the path (none repeats), so lz4/zstd ratios and the memcpy's cache misses are a recording's.
constexpr uint32_t kMessagesPerFile = 1024;

// One world for every case, built once outside the timed loops (URDF, Bullet, workbench
// texture); each case begins its own episode.
sim::SimWorld& training_world() {
  static sim::SimWorld world{sim::SimConfig{}};
  return world;
}

void begin_training_episode(sim::SimWorld& world, uint64_t episode) {
  world.begin_episode("train", episode % 2 ? -1 : +1, 1);  // the trainer alternates directions
}

// Observation-sized messages: a per-message header, then a camera frame rendered along the path.
std::vector<std::vector<uint8_t>> rendered_observations() {
  sim::SimWorld& world = training_world();
  uint64_t episode = 0;
  begin_training_episode(world, episode);
  std::vector<std::vector<uint8_t>> messages(kMessagesPerFile, std::vector<uint8_t>(kObservationBytes, 0));
  for (size_t i = 0; i < messages.size(); ++i) {
    const uint32_t step = static_cast<uint32_t>(i);
    std::memcpy(messages[i].data() + kStepOffsetBytes, &step, sizeof(step));  // headers differ, as in a recording
    world.observe(messages[i].data() + kHeaderBytes);
    if (world.expert_done()) begin_training_episode(world, ++episode);
    world.apply(world.expert_step(true), true, 0.0);
  }
  return messages;
}

const std::vector<std::vector<uint8_t>>& observations() {
  static const std::vector<std::vector<uint8_t>> messages = rendered_observations();
  return messages;
}

// A private folder under the system temp dir, removed with everything in it.
class TempDir {
 public:
  TempDir() : path_(std::filesystem::temp_directory_path() / ("vpf_bench_micro." + std::to_string(getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

void set_message_throughput(benchmark::State& state, uint64_t messages_per_iteration, size_t message_bytes) {
  const int64_t messages = state.iterations() * static_cast<int64_t>(messages_per_iteration);
  state.SetItemsProcessed(messages);
  state.SetBytesProcessed(messages * static_cast<int64_t>(message_bytes));
}

// ---- Simulation ----------------------------------------------------------------------

// One env step as `vpf sim --mode env` serves it: apply the action (IK, 8 Bullet
// sub-steps, reward), then render the next observation. The expert's camera-frame step
// stands in for the policy's action (a few vector ops) and keeps episodes full length.
void BM_SimEnvStep_PhysicsAndRender(benchmark::State& state) {
  sim::SimWorld& world = training_world();
  uint64_t episode = 0;
  begin_training_episode(world, episode);
  std::vector<uint8_t> rgb(kPixelBytes);
  for (auto _ : state) {
    const task::StepOutcome outcome = world.apply(world.expert_step(true), true, 0.0);
    world.observe(rgb.data());
    benchmark::DoNotOptimize(rgb.data());
    if (outcome.ended() || world.expert_done()) {
      state.PauseTiming();  // a reset is not a step
      begin_training_episode(world, ++episode);
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["episodes"] = static_cast<double>(episode);
}
BENCHMARK(BM_SimEnvStep_PhysicsAndRender)->Unit(benchmark::kMicrosecond);

// The camera alone: one 64x64 RGB render at the episode's start pose.
void BM_SimCameraRender_64x64(benchmark::State& state) {
  sim::SimWorld& world = training_world();
  begin_training_episode(world, 0);
  std::vector<uint8_t> rgb(kPixelBytes);
  for (auto _ : state) {
    world.observe(rgb.data());
    benchmark::DoNotOptimize(rgb.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SimCameraRender_64x64)->Unit(benchmark::kMicrosecond);

// ---- MCAP writer ---------------------------------------------------------------------

// Writes a whole recording (open, schema, channel, messages, summary, close); returns its bytes.
uint64_t write_observation_file(const std::string& file, mcap::Compression compression,
                                const std::vector<std::vector<uint8_t>>& messages) {
  mcap::WriterOptions options;
  options.compression = compression;
  mcap::McapWriter writer(file, options);
  const uint16_t channel = writer.add_channel(
      writer.add_schema("vpf::msg::Observation", "omgidl", "struct Observation {};"), "vpf/observation", "cdr");
  for (uint32_t i = 0; i < kMessagesPerFile; ++i) {
    const std::vector<uint8_t>& message = messages[i];
    const uint64_t time_ns = 32'000'000ull * i;  // one per 32 ms control step
    writer.write_message(channel, i, time_ns, time_ns, message.data(), message.size());
  }
  writer.close();
  return writer.bytes_written();
}

void BM_McapWriteFile_1024Observations(benchmark::State& state, mcap::Compression compression) {
  const std::vector<std::vector<uint8_t>>& messages = observations();
  const TempDir dir;
  const std::string file = dir.file("observations.mcap");
  uint64_t file_bytes = 0;
  for (auto _ : state) {
    file_bytes = write_observation_file(file, compression, messages);
    state.PauseTiming();  // removing the file is the OS's cost, not the writer's
    std::filesystem::remove(file);
    state.ResumeTiming();
  }
  set_message_throughput(state, kMessagesPerFile, kObservationBytes);
  state.counters["payload_to_file"] = static_cast<double>(kMessagesPerFile * kObservationBytes) / file_bytes;
}
BENCHMARK_CAPTURE(BM_McapWriteFile_1024Observations, none, mcap::Compression::none)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_McapWriteFile_1024Observations, lz4, mcap::Compression::lz4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_McapWriteFile_1024Observations, zstd, mcap::Compression::zstd)->Unit(benchmark::kMillisecond);

// Baseline: copying the same messages into one buffer of the uncompressed file's size,
// the least any writer must do with the bytes.
void BM_MemcpyBaseline_1024Observations(benchmark::State& state) {
  const std::vector<std::vector<uint8_t>>& messages = observations();
  std::vector<uint8_t> destination(kMessagesPerFile * kObservationBytes);
  for (auto _ : state) {
    for (uint32_t i = 0; i < kMessagesPerFile; ++i) {
      const std::vector<uint8_t>& message = messages[i];
      std::memcpy(destination.data() + i * kObservationBytes, message.data(), message.size());
    }
    benchmark::DoNotOptimize(destination.data());  // the copies are observed: not dead stores
    benchmark::ClobberMemory();
  }
  set_message_throughput(state, kMessagesPerFile, kObservationBytes);
}
BENCHMARK(BM_MemcpyBaseline_1024Observations)->Unit(benchmark::kMillisecond);

// ---- CRC-32 --------------------------------------------------------------------------

// Arguments: buffer sizes, one camera frame (12 KiB) and 1 MiB.
void crc_buffer_sizes(benchmark::internal::Benchmark* b) { b->Arg(12 << 10)->Arg(1 << 20); }

std::vector<uint8_t> crc_input(size_t size_bytes) {
  std::vector<uint8_t> bytes(size_bytes);
  for (size_t i = 0; i < size_bytes; ++i) bytes[i] = static_cast<uint8_t>(i * 131 + (i >> 8));
  return bytes;
}

// Both give the same CRC (same polynomial and conventions); a mismatch voids the comparison.
bool crcs_agree(const std::vector<uint8_t>& bytes) {
  const uLong zlib_crc = ::crc32(0L, bytes.data(), static_cast<uInt>(bytes.size()));
  return mcap::crc32(bytes.data(), bytes.size()) == static_cast<uint32_t>(zlib_crc);
}

void BM_Crc32_Mcap(benchmark::State& state) {
  const std::vector<uint8_t> bytes = crc_input(static_cast<size_t>(state.range(0)));
  if (!crcs_agree(bytes)) {
    state.SkipWithError("mcap::crc32 differs from zlib's crc32");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(mcap::crc32(bytes.data(), bytes.size()));
  state.SetBytesProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Crc32_Mcap)->Apply(crc_buffer_sizes);

// Baseline: zlib's crc32() on the same buffer.
void BM_Crc32_ZlibBaseline(benchmark::State& state) {
  const std::vector<uint8_t> bytes = crc_input(static_cast<size_t>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(::crc32(0L, bytes.data(), static_cast<uInt>(bytes.size())));
  }
  state.SetBytesProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Crc32_ZlibBaseline)->Apply(crc_buffer_sizes);

}  // namespace

BENCHMARK_MAIN();
