#pragma once
// A DDS type that carries a topic's serialized bytes untouched: the recorder reads
// samples as they were on the wire (CDR with its 4-byte encapsulation header) and
// the player writes them back byte for byte. It registers under the real type's
// name, so it matches the typed writers and readers of that topic.

#include <cstdint>
#include <string>
#include <vector>

#include <fastdds/dds/topic/TopicDataType.hpp>

namespace vpf::recorder {

struct RawSample {
  std::vector<uint8_t> cdr;  // encapsulation header + CDR body, as serialized by the writer
};

class RawPubSubType : public eprosima::fastdds::dds::TopicDataType {
 public:
  // max_serialized_bytes: the real type's bound, for preallocated histories.
  RawPubSubType(const std::string& type_name, uint32_t max_serialized_bytes);

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5 = false) override;
};

}  // namespace vpf::recorder
