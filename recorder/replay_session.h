#pragma once
// `vpf replay`: publishes a recording's messages back on their topics, with their
// types and their bytes unchanged, in recorded (log-time) order: at the recorded
// relative timing scaled by `rate`, or as fast as reliable readers take them
// (max_speed; nothing is lost, writers wait for slow readers). Observations may go out
// in batches (batch_observations): vpf's readers take them as single samples.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/participant.h"

namespace vpf::recorder {

struct ReplayOptions {
  std::string file;
  std::vector<std::string> topics;  // empty: every channel of the file
  double rate = 1.0;                // 2.0 plays twice as fast
  bool max_speed = false;
  bool loop = false;
  // vpf/observation goes out 8 to a sample on vpf/observation_batch (pipeline/batch_writer.h).
  bool batch_observations = false;
  std::optional<uint32_t> episode;  // only messages of this episode
  double start_s = 0;               // selection, relative to the recording's first message
  double end_s = -1;                // < 0: to the end
  uint32_t wait_subscribers = 1;    // before the first message
  double wait_timeout_s = 30;
  bool quiet = false;
};

struct ReplaySummary {
  uint64_t messages = 0;
  uint32_t loops = 0;
  double wall_s = 0;
  std::map<std::string, uint64_t> messages_per_topic;
};

ReplaySummary replay(const ReplayOptions& options, Participant& participant);
// The same on an injected time source (recorder/player_clock.h), for tests of its pacing.
class TimeSource;
ReplaySummary replay(const ReplayOptions& options, Participant& participant, TimeSource& time);

}  // namespace vpf::recorder
