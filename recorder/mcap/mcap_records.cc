#include "recorder/mcap/mcap_records.h"

#include <cstdio>

namespace vpf::mcap {

std::string op_name(uint8_t opcode) {
  static const char* const kNames[] = {"Header",        "Footer",          "Schema",       "Channel",
                                       "Message",       "Chunk",           "MessageIndex", "ChunkIndex",
                                       "Attachment",    "AttachmentIndex", "Statistics",   "Metadata",
                                       "MetadataIndex", "SummaryOffset",   "DataEnd"};
  if (opcode >= 1 && opcode <= 15) return kNames[opcode - 1];
  char hex[8];
  std::snprintf(hex, sizeof(hex), "0x%02X", opcode);
  return std::string("unknown (") + hex + ")";
}

size_t begin_record(ByteBuffer& out, Op op) {
  out.put_u8(static_cast<uint8_t>(op));
  size_t length_at = out.size();
  out.put_u64(0);
  return length_at;
}

void end_record(ByteBuffer& out, size_t length_at) { out.patch_u64(length_at, out.size() - length_at - 8); }

void encode_header(ByteBuffer& out, const Header& header) {
  size_t at = begin_record(out, Op::header);
  out.put_string(header.profile);
  out.put_string(header.library);
  end_record(out, at);
}

void encode_footer(ByteBuffer& out, const Footer& footer) {
  size_t at = begin_record(out, Op::footer);
  out.put_u64(footer.summary_start);
  out.put_u64(footer.summary_offset_start);
  out.put_u32(footer.summary_crc);
  end_record(out, at);
}

void encode_schema(ByteBuffer& out, const Schema& schema) {
  size_t at = begin_record(out, Op::schema);
  out.put_u16(schema.id);
  out.put_string(schema.name);
  out.put_string(schema.encoding);
  out.put_string(schema.data);
  end_record(out, at);
}

void encode_channel(ByteBuffer& out, const Channel& channel) {
  size_t at = begin_record(out, Op::channel);
  out.put_u16(channel.id);
  out.put_u16(channel.schema_id);
  out.put_string(channel.topic);
  out.put_string(channel.message_encoding);
  out.put_string_map(channel.metadata);
  end_record(out, at);
}

void encode_message_index(ByteBuffer& out, uint16_t channel_id,
                          const std::vector<std::pair<uint64_t, uint64_t>>& entries) {
  size_t at = begin_record(out, Op::message_index);
  out.put_u16(channel_id);
  out.put_u32(static_cast<uint32_t>(entries.size() * 16));
  for (const auto& [log_time_ns, offset] : entries) {
    out.put_u64(log_time_ns);
    out.put_u64(offset);
  }
  end_record(out, at);
}

void encode_chunk_index(ByteBuffer& out, const ChunkInfo& chunk) {
  size_t at = begin_record(out, Op::chunk_index);
  out.put_u64(chunk.start_ns);
  out.put_u64(chunk.end_ns);
  out.put_u64(chunk.offset);
  out.put_u64(chunk.length);
  out.put_u32(static_cast<uint32_t>(chunk.message_index_offsets.size() * 10));
  for (const auto& [channel_id, offset] : chunk.message_index_offsets) {
    out.put_u16(channel_id);
    out.put_u64(offset);
  }
  out.put_u64(chunk.message_index_length);
  out.put_string(chunk.compression);
  out.put_u64(chunk.compressed_size);
  out.put_u64(chunk.uncompressed_size);
  end_record(out, at);
}

void encode_statistics(ByteBuffer& out, const Statistics& stats) {
  size_t at = begin_record(out, Op::statistics);
  out.put_u64(stats.message_count);
  out.put_u16(static_cast<uint16_t>(stats.schema_count));
  out.put_u32(stats.channel_count);
  out.put_u32(stats.attachment_count);
  out.put_u32(stats.metadata_count);
  out.put_u32(stats.chunk_count);
  out.put_u64(stats.start_ns);
  out.put_u64(stats.end_ns);
  out.put_u32(static_cast<uint32_t>(stats.channel_message_counts.size() * 10));
  for (const auto& [channel_id, count] : stats.channel_message_counts) {
    out.put_u16(channel_id);
    out.put_u64(count);
  }
  end_record(out, at);
}

void encode_metadata(ByteBuffer& out, const Metadata& metadata) {
  size_t at = begin_record(out, Op::metadata);
  out.put_string(metadata.name);
  out.put_string_map(metadata.entries);
  end_record(out, at);
}

void encode_metadata_index(ByteBuffer& out, const MetadataIndex& index) {
  size_t at = begin_record(out, Op::metadata_index);
  out.put_u64(index.offset);
  out.put_u64(index.length);
  out.put_string(index.name);
  end_record(out, at);
}

void encode_summary_offset(ByteBuffer& out, const SummaryOffset& offset) {
  size_t at = begin_record(out, Op::summary_offset);
  out.put_u8(offset.group_opcode);
  out.put_u64(offset.group_start);
  out.put_u64(offset.group_length);
  end_record(out, at);
}

void encode_data_end(ByteBuffer& out, uint32_t data_section_crc) {
  size_t at = begin_record(out, Op::data_end);
  out.put_u32(data_section_crc);
  end_record(out, at);
}

}  // namespace vpf::mcap
