// Throughput for vpf's heaviest topic, 12 KB observations, and the compression ratio of
// image-like frames. It prints the figures (and records them as test properties) but
// asserts only correctness: timings on a shared machine or under sanitizers vary too much.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

#include "recorder/mcap/mcap_reader.h"
#include "recorder/mcap/mcap_writer.h"
#include "recorder/mcap/testing/mcap_test_files.h"

// Counts heap allocations, to show that writing a message allocates nothing.
static std::atomic<uint64_t> g_allocations{0};
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace vpf::mcap {
namespace {

constexpr size_t kMessageBytes = 12344;  // one vpf Observation sample (64x64x3 + header)
constexpr uint32_t kMessages = 8192;     // ~100 MB per run

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Figures {
  double write_mb_s;
  double read_mb_s;
  double ratio;  // uncompressed / compressed chunk bytes
};

Figures measure(const std::string& file, Compression compression, const std::vector<std::vector<uint8_t>>& frames,
                uint32_t messages = kMessages) {
  WriterOptions options;
  options.compression = compression;
  const double megabytes = static_cast<double>(kMessageBytes) * messages / 1e6;

  auto start = std::chrono::steady_clock::now();
  {
    McapWriter writer(file, options);
    uint16_t ch = writer.add_channel(writer.add_schema("vpf::Observation", "omgidl", "..."), "vpf/observation", "cdr");
    for (uint32_t i = 0; i < messages; ++i) {
      const std::vector<uint8_t>& frame = frames[i % frames.size()];
      writer.write_message(ch, i, 1000ull * i, 1000ull * i, frame.data(), frame.size());
      if (i % 2000 == 1999) writer.flush();  // the recorder flushes about once per second
    }
    writer.close();
  }
  const double write_s = seconds_since(start);

  start = std::chrono::steady_clock::now();
  McapReader reader(file);
  uint64_t count = 0;
  uint64_t checksum = 0;
  reader.for_each_message([&](const Message& m) {
    ++count;
    checksum += m.data[m.size / 2];
  });
  const double read_s = seconds_since(start);
  EXPECT_EQ(count, messages);
  EXPECT_GT(checksum, 0u);

  Statistics stats = reader.statistics();
  return Figures{
      megabytes / write_s, megabytes / read_s,
      static_cast<double>(stats.chunk_uncompressed_bytes) / static_cast<double>(stats.chunk_compressed_bytes)};
}

TEST(McapThroughput, TwelveKilobyteObservations) {
  testing::ScratchDir dir("throughput");
  std::vector<std::vector<uint8_t>> frames;
  for (uint64_t f = 0; f < 256; ++f) frames.push_back(testing::image_like_payload(f, kMessageBytes));

  std::printf("%-6s %12s %12s %10s   (%u messages of %zu bytes: 64x64 RGB frames, noise +-3)\n", "codec", "write MB/s",
              "read MB/s", "ratio", kMessages, kMessageBytes);
  for (Compression c : {Compression::none, Compression::lz4, Compression::zstd}) {
    std::string name(compression_name(c));
    if (name.empty()) name = "none";
    Figures f = measure(dir.file(name + ".mcap"), c, frames);
    std::printf("%-6s %12.0f %12.0f %10.2f\n", name.c_str(), f.write_mb_s, f.read_mb_s, f.ratio);
    RecordProperty(name + "_write_mb_s", std::to_string(static_cast<int>(f.write_mb_s)));
    RecordProperty(name + "_read_mb_s", std::to_string(static_cast<int>(f.read_mb_s)));
    RecordProperty(name + "_ratio", std::to_string(f.ratio));
    // Sensor noise defeats LZ4's matching more than zstd's entropy coding.
    if (c == Compression::lz4) {
      EXPECT_GT(f.ratio, 1.05);
    } else if (c == Compression::zstd) {
      EXPECT_GT(f.ratio, 1.5);
    }
  }
}

TEST(McapThroughput, WritingAMessageAllocatesNothing) {
  testing::ScratchDir dir("alloc");
  McapWriter writer(dir.file("alloc.mcap"), {});
  uint16_t a = writer.add_channel(0, "a", "cdr");
  uint16_t b = writer.add_channel(0, "b", "cdr");
  std::vector<uint8_t> frame = testing::image_like_payload(1);
  auto write_some = [&](uint32_t n) {
    for (uint32_t i = 0; i < n; ++i) {
      writer.write_message(i % 2 ? a : b, i, i, i, frame.data(), frame.size());
    }
  };
  write_some(300);  // the first chunk sizes every buffer
  writer.flush();
  const uint64_t before = g_allocations.load();
  write_some(300);  // ~3.7 MB: stays in one (4 MB) chunk
  EXPECT_EQ(g_allocations.load() - before, 0u);
  writer.flush();
  writer.close();
}

// Rendered frames carry little noise (+-1 level here): the case of `vpf sim` without --noise.
TEST(McapThroughput, CompressionRatioOfLowNoiseRenders) {
  testing::ScratchDir dir("ratio");
  std::vector<std::vector<uint8_t>> frames;
  for (uint64_t f = 0; f < 256; ++f) frames.push_back(testing::image_like_payload(f, kMessageBytes, 1));
  for (Compression c : {Compression::lz4, Compression::zstd}) {
    std::string name(compression_name(c));
    Figures f = measure(dir.file(name + ".mcap"), c, frames, 2048);
    std::printf("%-6s ratio %.2f on low-noise 64x64 renders (write %.0f MB/s, read %.0f MB/s)\n", name.c_str(), f.ratio,
                f.write_mb_s, f.read_mb_s);
    RecordProperty(name + "_ratio_low_noise", std::to_string(f.ratio));
    EXPECT_GT(f.ratio, 1.5);
  }
}

}  // namespace
}  // namespace vpf::mcap
