#include "pipeline/sample_identity.h"

#include <cstdio>
#include <cstring>

#include <fastdds/dds/subscriber/SampleInfo.hpp>

namespace vpf {
namespace {

int64_t to_ns(const eprosima::fastrtps::rtps::Time_t& t) {
  return static_cast<int64_t>(t.seconds()) * 1'000'000'000 + static_cast<int64_t>(t.nanosec());
}

}  // namespace

SampleIdentity identity_of(const eprosima::fastdds::dds::SampleInfo& info) {
  SampleIdentity id;
  const auto& guid = info.sample_identity.writer_guid();
  std::memcpy(id.writer_guid.data(), guid.guidPrefix.value, 12);
  std::memcpy(id.writer_guid.data() + 12, guid.entityId.value, 4);
  id.sequence_number = info.sample_identity.sequence_number().to64long();
  id.source_stamp_ns = to_ns(info.source_timestamp);
  id.reception_stamp_ns = to_ns(info.reception_timestamp);
  return id;
}

std::string guid_to_string(const std::array<uint8_t, 16>& guid) {
  std::string text;
  char byte[3];
  for (size_t i = 0; i < guid.size(); ++i) {
    std::snprintf(byte, sizeof byte, "%02x", guid[i]);
    text += byte;
    if (i == 11) text += '|';
  }
  return text;
}

}  // namespace vpf
