#include "recorder/mcap/chunk_builder.h"

#include <algorithm>
#include <cstring>

#include "recorder/mcap/crc32.h"
#include "recorder/mcap/mcap_records.h"

namespace vpf::mcap {

ChunkBuilder::ChunkBuilder(size_t expected_size_bytes) : crc_state_(kCrc32Init) {
  // Room for one more message past the threshold, which is when the chunk is closed;
  // larger chunks grow on demand rather than reserving gigabytes up front.
  const size_t cap = size_t{64} << 20;
  records_.reserve(std::min(expected_size_bytes, cap) + std::min(expected_size_bytes, cap) / 4 + 4096);
}

void ChunkBuilder::add_message(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns, uint64_t publish_time_ns,
                               const uint8_t* data, size_t size) {
  uint64_t offset = records_.size();
  uint8_t* out = records_.extend(kMessagePrefixSize + size);
  out[0] = static_cast<uint8_t>(Op::message);
  ByteBuffer::store_le<uint64_t>(out + 1, 2 + 4 + 8 + 8 + size);
  ByteBuffer::store_le<uint16_t>(out + 9, channel_id);
  ByteBuffer::store_le<uint32_t>(out + 11, sequence);
  ByteBuffer::store_le<uint64_t>(out + 15, log_time_ns);
  ByteBuffer::store_le<uint64_t>(out + 23, publish_time_ns);
  if (size > 0) std::memcpy(out + kMessagePrefixSize, data, size);
  crc_state_ = crc32_update(crc_state_, out, kMessagePrefixSize + size);

  if (message_count_ == 0 || log_time_ns < start_ns_) start_ns_ = log_time_ns;
  if (message_count_ == 0 || log_time_ns > end_ns_) end_ns_ = log_time_ns;
  ++message_count_;

  if (channel_id >= indexes_.size()) indexes_.resize(size_t{channel_id} + 1);
  IndexEntries& entries = indexes_[channel_id];
  if (entries.empty()) {
    if (!channels_.empty() && channels_.back() > channel_id) channels_sorted_ = false;
    channels_.push_back(channel_id);
  }
  entries.emplace_back(log_time_ns, offset);
}

uint32_t ChunkBuilder::crc() const { return crc32_final(crc_state_); }

const std::vector<uint16_t>& ChunkBuilder::channels() {
  if (!channels_sorted_) std::sort(channels_.begin(), channels_.end());
  channels_sorted_ = true;
  return channels_;
}

void ChunkBuilder::clear() {
  for (uint16_t id : channels_) indexes_[id].clear();
  channels_.clear();
  channels_sorted_ = true;
  records_.clear();
  crc_state_ = kCrc32Init;
  start_ns_ = end_ns_ = 0;
  message_count_ = 0;
}

}  // namespace vpf::mcap
