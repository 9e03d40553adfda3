#pragma once
// The identity of one received sample, kept for the recorder and for loss counting:
// which writer sent it, its sequence number there, and when (source and reception).

#include <array>
#include <cstdint>
#include <string>

namespace eprosima::fastdds::dds {
struct SampleInfo;
}

namespace vpf {

struct SampleIdentity {
  std::array<uint8_t, 16> writer_guid{};  // GUID prefix (12) + entity id (4)
  uint64_t sequence_number = 0;           // 1-based, per writer
  int64_t source_stamp_ns = 0;            // writer's clock (system time)
  int64_t reception_stamp_ns = 0;         // reader's clock (system time)
};

SampleIdentity identity_of(const eprosima::fastdds::dds::SampleInfo& info);
std::string guid_to_string(const std::array<uint8_t, 16>& guid);

template <class T>
struct Sample {
  T data;
  SampleIdentity id;
};

}  // namespace vpf
