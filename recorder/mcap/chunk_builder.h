#pragma once
// The chunk being filled: Message records appended back to back (the uncompressed
// `records` of a Chunk), their CRC computed while the bytes are still in cache, the time
// range, and one message index per channel. clear() keeps every buffer's capacity, so a
// recording allocates nothing per message once the first chunk has been built.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "recorder/mcap/byte_buffer.h"

namespace vpf::mcap {

class ChunkBuilder {
 public:
  using IndexEntries = std::vector<std::pair<uint64_t, uint64_t>>;  // (log time, offset)

  explicit ChunkBuilder(size_t expected_size_bytes);

  void add_message(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns, uint64_t publish_time_ns,
                   const uint8_t* data, size_t size);

  bool empty() const { return message_count_ == 0; }
  size_t size_bytes() const { return records_.size(); }
  const ByteBuffer& records() const { return records_; }
  uint32_t crc() const;  // CRC-32 of records()
  uint64_t start_ns() const { return start_ns_; }
  uint64_t end_ns() const { return end_ns_; }
  uint64_t message_count() const { return message_count_; }

  // The channels that have messages in this chunk, in ascending id order.
  const std::vector<uint16_t>& channels();
  const IndexEntries& index(uint16_t channel_id) const { return indexes_[channel_id]; }

  void clear();

 private:
  ByteBuffer records_;
  uint32_t crc_state_;
  uint64_t start_ns_ = 0;
  uint64_t end_ns_ = 0;
  uint64_t message_count_ = 0;
  std::vector<IndexEntries> indexes_;  // by channel id; grown to the largest id seen
  std::vector<uint16_t> channels_;
  bool channels_sorted_ = true;
};

}  // namespace vpf::mcap
