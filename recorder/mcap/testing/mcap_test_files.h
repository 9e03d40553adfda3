#pragma once
// Helpers shared by the MCAP tests (tests/unit/mcap_*_test.cc): a scratch directory per
// test, deterministic payloads, owned copies of read messages, byte-level file surgery.
// Header-only and test-only; nothing in vpf_mcap includes it.

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "recorder/mcap/mcap_reader.h"

namespace vpf::mcap::testing {

// A fresh directory under the system temp dir, removed with the object.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name) {
    path_ = std::filesystem::temp_directory_path() / ("vpf_mcap_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// A message as the tests keep it: everything the reader delivered, bytes copied.
struct OwnedMessage {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time_ns = 0;
  uint64_t publish_time_ns = 0;
  std::vector<uint8_t> data;
  bool operator==(const OwnedMessage&) const = default;
};

inline OwnedMessage own(const Message& m) {
  return OwnedMessage{m.channel_id, m.sequence, m.log_time_ns, m.publish_time_ns,
                      std::vector<uint8_t>(m.data, m.data + m.size)};
}

inline std::vector<OwnedMessage> read_all(const std::string& file, const ReadFilter& filter = {}) {
  McapReader reader(file);
  std::vector<OwnedMessage> out;
  reader.for_each_message([&](const Message& m) { out.push_back(own(m)); }, filter);
  return out;
}

// Bytes that differ per (seed, index) so a misplaced or corrupted byte is always noticed.
inline std::vector<uint8_t> payload(uint64_t seed, size_t size) {
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + size);
  std::vector<uint8_t> bytes(size);
  for (auto& b : bytes) b = static_cast<uint8_t>(rng());
  return bytes;
}

// A 64x64 RGB camera frame like vpf's observations: a dark line on a bright workbench with
// sensor noise of +-noise levels, after the few header bytes of the CDR sample.
inline std::vector<uint8_t> image_like_payload(uint64_t frame, size_t size = 12344, int noise_levels = 3) {
  std::vector<uint8_t> bytes(size, 0);
  std::mt19937 rng(static_cast<uint32_t>(frame));
  std::uniform_int_distribution<int> noise(-noise_levels, noise_levels);
  const size_t header = size > 64 * 64 * 3 ? size - 64 * 64 * 3 : 0;
  for (size_t i = 0; i < header; ++i) bytes[i] = static_cast<uint8_t>((frame >> (8 * (i % 8))) + i);
  for (size_t p = 0; header + 3 * p + 2 < size; ++p) {
    int row = static_cast<int>(p / 64);
    int col = static_cast<int>(p % 64);
    int line_col = 20 + static_cast<int>((frame + static_cast<uint64_t>(row)) % 24);
    int base = std::abs(col - line_col) < 3 ? 40 : 200;
    for (int c = 0; c < 3; ++c) {
      bytes[header + 3 * p + c] = static_cast<uint8_t>(std::clamp(base + noise(rng) + c, 0, 255));
    }
  }
  return bytes;
}

inline std::vector<uint8_t> read_bytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

inline void write_bytes(const std::string& file, const uint8_t* data, size_t size) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

inline void write_bytes(const std::string& file, const std::vector<uint8_t>& bytes) {
  write_bytes(file, bytes.data(), bytes.size());
}

}  // namespace vpf::mcap::testing
