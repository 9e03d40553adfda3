#pragma once
// What the recorder and player know about each vpf topic: its DDS type name, the
// bound of its serialized size, its QoS profiles, and the MCAP schema (the IDL text,
// encoding "omgidl"; messages are "cdr").

#include <optional>
#include <string>
#include <vector>

#include "pipeline/topics.h"

namespace vpf::recorder {

struct TopicInfo {
  std::string topic;      // "vpf/observation"
  std::string type_name;  // "vpf::msg::Observation"
  uint32_t max_serialized_bytes;
  std::string writer_profile, reader_profile;
  // The step key's episode field, for `vpf replay --episode N` (nullopt: no episode).
  std::optional<uint32_t> (*episode_of)(const std::vector<uint8_t>& cdr);
  // A batch topic that carries this topic's samples K at a time (vpf/observation_batch):
  // the recorder reads it too and stores its samples one by one on this channel.
  struct BatchSource {
    std::string topic, type_name, reader_profile;
    uint32_t max_serialized_bytes;
  };
  std::optional<BatchSource> batch;
};

const std::vector<TopicInfo>& vpf_topics();
const TopicInfo* find_topic(const std::string& topic);  // nullptr if not a vpf topic
std::string known_topic_names();                        // "vpf/observation, vpf/action, ..."
const std::string& idl_schema_text();                   // idl/vpf_topics.idl, embedded at build time
std::optional<msg::Episode> decode_episode(const std::vector<uint8_t>& cdr);

}  // namespace vpf::recorder
