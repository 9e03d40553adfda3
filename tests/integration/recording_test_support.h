#pragma once
// Reading recordings back in integration tests.

#include <map>
#include <string>
#include <vector>

#include <unistd.h>
#include <gtest/gtest.h>

#include "recorder/mcap/mcap_reader.h"

namespace vpf::testing {

struct RecordedSample {
  std::string topic;
  uint32_t sequence;
  uint64_t log_time_ns;
  std::vector<uint8_t> cdr;
};

// Every message of a file in log-time order, with its topic.
inline std::vector<RecordedSample> read_recording(const std::string& file) {
  mcap::McapReader reader(file);
  std::vector<RecordedSample> samples;
  reader.for_each_message([&](const mcap::Message& m) {
    samples.push_back({reader.channels().at(m.channel_id).topic, m.sequence, m.log_time_ns,
                       std::vector<uint8_t>(m.data, m.data + m.size)});
  });
  return samples;
}

// The payloads of one topic, in recorded order.
inline std::vector<std::vector<uint8_t>> payloads(const std::vector<RecordedSample>& samples, const std::string& topic) {
  std::vector<std::vector<uint8_t>> out;
  for (const auto& s : samples)
    if (s.topic == topic) out.push_back(s.cdr);
  return out;
}

inline std::string temp_file(const std::string& name) {
  return ::testing::TempDir() + "vpf_" + std::to_string(getpid()) + "_" + name;
}

}  // namespace vpf::testing
