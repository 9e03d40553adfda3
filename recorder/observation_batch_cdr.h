#pragma once
// Cuts the observations out of a vpf/observation_batch sample's CDR bytes. The IDL keeps
// every observation 8-byte aligned inside the batch, so observation i's bytes are exactly
// those of its own vpf/observation sample: the recorder stores a batched stream as single
// observations, byte for byte what a writer of single samples would have sent, without
// deserializing anything (tests/unit/recorder_observation_batch_cdr_test.cc checks this
// against Fast DDS's own serialization).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vpf::recorder {

struct ObservationBatchView {
  uint64_t first_sequence = 0;
  uint32_t count = 0;
  // Observation i as a complete CDR sample (encapsulation header + body).
  std::vector<uint8_t> observation_cdr(uint32_t i) const;

  const uint8_t* header = nullptr;  // the batch's 4-byte encapsulation header
  const uint8_t* first = nullptr;   // observation 0's body
};

constexpr size_t kCdrEncapsulationBytes = 4;
constexpr size_t kBatchFieldsBytes = 16;  // first_sequence, count, reserved
constexpr size_t kObservationCdrBodyBytes = 12344;

// The batch's observations, or nullopt with `error` set (too short, not little-endian
// CDR, a count above the batch size).
std::optional<ObservationBatchView> view_observation_batch(const std::vector<uint8_t>& cdr, std::string& error);

}  // namespace vpf::recorder
