#pragma once
// Walks an MCAP file record by record from a given offset, for readers of files without
// a summary and for recover(). It never trusts a length field: a record that would end
// past the end of the file stops the walk with a reason ("truncated at offset N inside a
// Chunk record ..."), it is not read.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include "recorder/mcap/byte_buffer.h"
#include "recorder/mcap/file_source.h"

namespace vpf::mcap {

struct RawRecord {
  uint8_t opcode = 0;
  uint64_t offset = 0;               // of the opcode, from the start of the file
  uint64_t length = 0;               // of the content (the record is 9 + length bytes)
  const uint8_t* content = nullptr;  // the first `loaded` content bytes, valid until next()
  uint64_t loaded = 0;
};

class RecordScanner {
 public:
  // Scans [start, end) of `source`; `end` is usually the file size.
  RecordScanner(const FileSource& source, uint64_t start, uint64_t end);

  // Returns the next complete record, loading at most `max_load` bytes of its content.
  // Returns false at `end`, or when the next record does not fit before `end`
  // (stop_reason() then says where and why).
  bool next(RawRecord& out, uint64_t max_load = std::numeric_limits<uint64_t>::max());

  // Offset just past the last complete record returned.
  uint64_t position() const { return position_; }
  // Empty after a clean stop at `end`.
  const std::string& stop_reason() const { return stop_reason_; }

 private:
  const FileSource& source_;
  uint64_t position_;
  uint64_t end_;
  ByteBuffer content_;
  std::string stop_reason_;
};

}  // namespace vpf::mcap
