#pragma once
// Reading recordings back in integration tests.

#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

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
inline std::vector<std::vector<uint8_t>> payloads(const std::vector<RecordedSample>& samples,
                                                  const std::string& topic) {
  std::vector<std::vector<uint8_t>> out;
  for (const auto& s : samples)
    if (s.topic == topic) out.push_back(s.cdr);
  return out;
}

// What `vpf bag recover` made of a killed recorder's file: the sim's observations 1..k with no
// hole, more than `min_count` of them, the last logged at most the flush interval (0.5 s)
// plus scheduling slack before the kill.
inline void expect_recovered_up_to_the_kill(const std::string& recovered_file, uint64_t killed_at_ns,
                                            uint32_t min_count = 100) {
  uint32_t expected = 1;
  uint64_t last_log_ns = 0;
  for (const auto& s : read_recording(recovered_file)) {
    if (s.topic != "vpf/observation") continue;
    ASSERT_EQ(s.sequence, expected++) << "a message before the last flush is missing";
    last_log_ns = s.log_time_ns;
  }
  EXPECT_GT(expected, min_count);
  EXPECT_GT(last_log_ns + 1'500'000'000ull, killed_at_ns)
      << "the recovered file ends " << (killed_at_ns - last_log_ns) * 1e-9 << " s before the kill";
}

inline std::string temp_file(const std::string& name) {
  return ::testing::TempDir() + "vpf_" + std::to_string(getpid()) + "_" + name;
}

}  // namespace vpf::testing
