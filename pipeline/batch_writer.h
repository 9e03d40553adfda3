#pragma once
// Writes observations OBSERVATION_BATCH_SIZE at a time on vpf/observation_batch, for
// streams at full rate (a replay into training, expert streaming): one DDS sample per
// batch instead of per image. vpf's readers of vpf/observation read the batch topic too
// and number the observations as this writer counts them (first_sequence + i), so a
// reader, the monitor and the recorder's loss checks see one gap-free stream.
// Lock-step traffic stays on vpf/observation: a batch waits for its last image.

#include <chrono>
#include <cstdint>

#include "pipeline/writer.h"

namespace vpf {

class ObservationBatchWriter {
 public:
  explicit ObservationBatchWriter(Participant& participant);
  ~ObservationBatchWriter();  // flushes; a write that fails here is dropped with the writer
  ObservationBatchWriter(const ObservationBatchWriter&) = delete;
  ObservationBatchWriter& operator=(const ObservationBatchWriter&) = delete;

  // Queues `observation`; writes the batch once it is full. False only when a stop was
  // requested while blocked (as Writer<T>::write).
  bool write(const msg::Observation& observation);
  // Writes a partly filled batch now (at an episode's end, before waiting for readers).
  bool flush();
  size_t matched_readers() const { return writer_.matched_readers(); }
  bool wait_for_readers(size_t count, std::chrono::milliseconds timeout) const {
    return writer_.wait_for_readers(count, timeout);
  }
  // Flushes, then waits for every reader's acknowledgement.
  bool wait_acknowledged(std::chrono::milliseconds timeout);
  uint64_t observations_written() const { return next_sequence_ - 1 - batch_.count(); }
  uint64_t batches_written() const { return batches_written_; }

 private:
  Writer<msg::ObservationBatch> writer_;
  msg::ObservationBatch batch_;
  uint64_t next_sequence_ = 1;  // of the next observation queued
  uint64_t batches_written_ = 0;
};

}  // namespace vpf
