#pragma once
// Recorded vpf/observation bytes back into a message (for batching on replay, and for the
// Foxglove channels of a recording). Built once: a generated PubSubType's constructor
// registers type objects (~70 us, measured with perf).

#include <cstdint>
#include <cstring>

#include "pipeline/topics.h"

namespace vpf::recorder {

class ObservationDecoder {
 public:
  ObservationDecoder() : payload_(type_.m_typeSize) {}
  // nullptr when the bytes are not an Observation; the result lives until the next call.
  const msg::Observation* decode(const uint8_t* cdr, size_t size) {
    if (size > payload_.max_size) return nullptr;
    std::memcpy(payload_.data, cdr, size);
    payload_.length = static_cast<uint32_t>(size);
    return type_.deserialize(&payload_, &observation_) ? &observation_ : nullptr;
  }

 private:
  TopicTraits<msg::Observation>::PubSubType type_;
  eprosima::fastrtps::rtps::SerializedPayload_t payload_;
  msg::Observation observation_;
};

}  // namespace vpf::recorder
