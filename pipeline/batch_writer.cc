#include "pipeline/batch_writer.h"

namespace vpf {

ObservationBatchWriter::ObservationBatchWriter(Participant& participant) : writer_(participant) {
  batch_.count(0);
  batch_.first_sequence(1);
}

ObservationBatchWriter::~ObservationBatchWriter() {
  try {
    flush();
  } catch (...) {  // a reader that stopped taking: the destructor must not throw
  }
}

bool ObservationBatchWriter::write(const msg::Observation& observation) {
  if (batch_.count() == 0) batch_.first_sequence(next_sequence_);
  batch_.observations()[batch_.count()] = observation;
  batch_.count(batch_.count() + 1);
  ++next_sequence_;
  return batch_.count() < msg::OBSERVATION_BATCH_SIZE || flush();
}

bool ObservationBatchWriter::flush() {
  if (batch_.count() == 0) return true;
  const bool written = writer_.write(batch_);
  ++batches_written_;
  batch_.count(0);
  return written;
}

bool ObservationBatchWriter::wait_acknowledged(std::chrono::milliseconds timeout) {
  return flush() && writer_.wait_acknowledged(timeout);
}

}  // namespace vpf
