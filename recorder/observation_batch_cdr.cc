#include "recorder/observation_batch_cdr.h"

#include <cstring>

#include "idl/vpf_topics.h"

namespace vpf::recorder {

namespace {

template <class T>
T little_endian_at(const uint8_t* p) {
  T value = 0;
  for (size_t i = 0; i < sizeof(T); ++i) value |= static_cast<T>(p[i]) << (8 * i);
  return value;
}

}  // namespace

std::vector<uint8_t> ObservationBatchView::observation_cdr(uint32_t i) const {
  std::vector<uint8_t> cdr(kCdrEncapsulationBytes + kObservationCdrBodyBytes);
  std::memcpy(cdr.data(), header, kCdrEncapsulationBytes);
  std::memcpy(cdr.data() + kCdrEncapsulationBytes, first + size_t{i} * kObservationCdrBodyBytes,
              kObservationCdrBodyBytes);
  return cdr;
}

std::optional<ObservationBatchView> view_observation_batch(const std::vector<uint8_t>& cdr, std::string& error) {
  if (cdr.size() < kCdrEncapsulationBytes + kBatchFieldsBytes) {
    error = "a batch of " + std::to_string(cdr.size()) + " bytes is shorter than its header";
    return std::nullopt;
  }
  // 0x00 0x01: plain CDR, little-endian (what Fast DDS writes on this platform).
  if (cdr[0] != 0x00 || cdr[1] != 0x01) {
    error = "a batch not in little-endian CDR (encapsulation " + std::to_string(cdr[0]) + "," + std::to_string(cdr[1]) +
            ")";
    return std::nullopt;
  }
  ObservationBatchView view;
  const uint8_t* body = cdr.data() + kCdrEncapsulationBytes;
  view.first_sequence = little_endian_at<uint64_t>(body);
  view.count = little_endian_at<uint32_t>(body + 8);
  view.header = cdr.data();
  view.first = body + kBatchFieldsBytes;
  const size_t needed = kCdrEncapsulationBytes + kBatchFieldsBytes + size_t{view.count} * kObservationCdrBodyBytes;
  if (view.count > msg::OBSERVATION_BATCH_SIZE || cdr.size() < needed) {
    error = "a batch claims " + std::to_string(view.count) + " observations in " + std::to_string(cdr.size()) +
            " bytes (at most " + std::to_string(msg::OBSERVATION_BATCH_SIZE) + ")";
    return std::nullopt;
  }
  return view;
}

}  // namespace vpf::recorder
