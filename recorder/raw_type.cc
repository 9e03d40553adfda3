#include "recorder/raw_type.h"

#include <cstring>

#include "pipeline/topics.h"

namespace vpf::recorder {

RawPubSubType::RawPubSubType(const std::string& type_name, uint32_t max_serialized_bytes) {
  setName(type_name.c_str());
  m_typeSize = max_serialized_bytes;
  m_isGetKeyDefined = false;  // vpf topics are keyless
  // As the typed topics do (pipeline/participant.h): Fast DDS 2.9 crashes in any process
  // that discovers a type object holding an array of structs.
  if (type_name == TopicTraits<msg::ObservationBatch>::type_name) {
    auto_fill_type_object(false);
    auto_fill_type_information(false);
  }
}

bool RawPubSubType::serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) {
  const auto& sample = *static_cast<RawSample*>(data);
  if (sample.cdr.size() < 4 || sample.cdr.size() > payload->max_size) return false;
  std::memcpy(payload->data, sample.cdr.data(), sample.cdr.size());
  payload->length = static_cast<uint32_t>(sample.cdr.size());
  // The first two bytes are the encapsulation identifier (CDR_BE / CDR_LE).
  payload->encapsulation = sample.cdr[1] == 1 ? CDR_LE : CDR_BE;
  return true;
}

bool RawPubSubType::deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) {
  auto& sample = *static_cast<RawSample*>(data);
  sample.cdr.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<uint32_t()> RawPubSubType::getSerializedSizeProvider(void* data) {
  return [data] { return static_cast<uint32_t>(static_cast<RawSample*>(data)->cdr.size()); };
}

void* RawPubSubType::createData() { return new RawSample(); }
void RawPubSubType::deleteData(void* data) { delete static_cast<RawSample*>(data); }

bool RawPubSubType::getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) { return false; }

}  // namespace vpf::recorder
