#pragma once
// `vpf record`: subscribes to vpf topics and writes every sample, as the raw CDR bytes
// it received, into MCAP files (channel schema: the topic type's IDL text, "omgidl";
// messages "cdr"; log time = when the recorder took the sample (strictly increasing per
// topic, so log-time order is the writer's order), publish time = the DDS source
// timestamp, sequence = the DDS writer's sequence number). Chunks are flushed at least every flush interval,
// so a killed recorder loses at most that much. Pause/resume/stop arrive on
// vpf/recorder_control; progress goes out on vpf/recorder_status. With `foxglove`, each
// observation also gets Foxglove channels (foxglove/envN/camera, foxglove/envN/tf).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "pipeline/participant.h"
#include "recorder/mcap/mcap_writer.h"
#include "recorder/topic_catalog.h"

namespace vpf::recorder {

struct RecordOptions {
  std::string output_file;               // RUN.mcap; with splits RUN_000.mcap, RUN_001.mcap, ...
  std::vector<const TopicInfo*> topics;  // what to record
  mcap::Compression compression = mcap::Compression::none;
  uint64_t split_size_bytes = 0;                // 0: no size split
  double split_duration_s = 0;                  // 0: no time split
  double flush_interval_s = 0.5;                // the most a killed recorder may lose
  double duration_s = 0;                        // 0: until SIGINT / SIGTERM / a stop command
  std::map<std::string, std::string> metadata;  // written as the "vpf" metadata record
  // Also write each observation as Foxglove's camera image and TCP transform
  // (foxglove/observation_views.h), so that a recording opens in Foxglove with pictures.
  bool foxglove = true;
  bool quiet = false;
};

struct RecordSummary {
  uint64_t messages = 0;
  uint64_t bytes = 0;
  std::vector<std::string> files;
  std::map<std::string, uint64_t> messages_per_topic;
};

RecordSummary record(const RecordOptions& options, Participant& participant);
std::string split_file_name(const std::string& output_file, size_t index);

}  // namespace vpf::recorder
