#include "recorder/mcap/record_scanner.h"

#include <algorithm>

#include "recorder/mcap/byte_parser.h"
#include "recorder/mcap/mcap_error.h"
#include "recorder/mcap/mcap_records.h"

namespace vpf::mcap {

RecordScanner::RecordScanner(const FileSource& source, uint64_t start, uint64_t end)
    : source_(source), position_(start), end_(std::min(end, source.size())) {}

bool RecordScanner::next(RawRecord& out, uint64_t max_load) {
  if (position_ >= end_) return false;
  uint8_t prefix[kRecordPrefixSize];
  uint64_t available = end_ - position_;
  if (available < kRecordPrefixSize) {
    source_.read(position_, static_cast<size_t>(available), prefix, "record");
    stop_reason_ = "truncated" + at_offset(end_) + " inside the prefix of a " + op_name(prefix[0]) +
                   " record that starts" + at_offset(position_);
    return false;
  }
  source_.read(position_, kRecordPrefixSize, prefix, "record");
  uint64_t length = load_le<uint64_t>(prefix + 1);
  if (length > available - kRecordPrefixSize) {
    stop_reason_ = "truncated" + at_offset(end_) + " inside a " + op_name(prefix[0]) + " record that starts" +
                   at_offset(position_) + " (" + std::to_string(length) + " content bytes announced, " +
                   std::to_string(available - kRecordPrefixSize) + " present)";
    return false;
  }
  out.opcode = prefix[0];
  out.offset = position_;
  out.length = length;
  out.loaded = std::min(length, max_load);
  content_.resize(static_cast<size_t>(out.loaded));
  source_.read(position_ + kRecordPrefixSize, content_.size(), content_.data(), op_name(out.opcode) + " record");
  out.content = content_.data();
  position_ += kRecordPrefixSize + length;
  return true;
}

}  // namespace vpf::mcap
