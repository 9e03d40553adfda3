// McapWriter::write_summary: everything after the data section (mcap_writer.h).
#include "recorder/mcap/crc32.h"
#include "recorder/mcap/mcap_writer.h"

namespace vpf::mcap {

void McapWriter::write_summary() {
  // DataEnd carries the CRC of every byte before it, magic and Header included (as the
  // reference writers compute it).
  encode_data_end(scratch_, sink_.crc());
  write_record_buffer();

  // The summary CRC runs from here through the Footer's two offsets.
  sink_.restart_crc();
  const uint64_t summary_start = sink_.position();
  std::vector<SummaryOffset> groups;
  auto write_group = [&](Op op) {
    if (scratch_.empty()) return;
    groups.push_back(SummaryOffset{static_cast<uint8_t>(op), sink_.position(), scratch_.size()});
    write_record_buffer();
  };

  for (const auto& [id, schema] : schemas_) encode_schema(scratch_, schema);
  write_group(Op::schema);
  for (const auto& [id, channel] : channels_) encode_channel(scratch_, channel);
  write_group(Op::channel);

  stats_.schema_count = static_cast<uint32_t>(schemas_.size());
  stats_.channel_count = static_cast<uint32_t>(channels_.size());
  stats_.metadata_count = static_cast<uint32_t>(metadata_indexes_.size());
  stats_.chunk_count = static_cast<uint32_t>(chunk_indexes_.size());
  stats_.channel_message_counts.clear();
  for (const auto& [id, channel] : channels_) stats_.channel_message_counts[id] = counts_[id];
  encode_statistics(scratch_, stats_);
  write_group(Op::statistics);

  for (const ChunkInfo& chunk : chunk_indexes_) encode_chunk_index(scratch_, chunk);
  write_group(Op::chunk_index);
  for (const MetadataIndex& index : metadata_indexes_) encode_metadata_index(scratch_, index);
  write_group(Op::metadata_index);

  const uint64_t summary_offset_start = sink_.position();
  for (const SummaryOffset& group : groups) encode_summary_offset(scratch_, group);
  write_record_buffer();

  encode_footer(scratch_, Footer{summary_start, summary_offset_start, 0});
  const size_t crc_covered = scratch_.size() - 4;  // all of the Footer but its CRC field
  uint32_t summary_crc = crc32_combine(sink_.crc(), crc32(scratch_.data(), crc_covered), crc_covered);
  scratch_.patch_u32(crc_covered, summary_crc);
  scratch_.append(kMagic, kMagicSize);
  write_record_buffer();
}

}  // namespace vpf::mcap
