// The parsing half of mcap_records.h.
#include "recorder/mcap/mcap_records.h"

namespace vpf::mcap {
namespace {

// Map<uint16, uint64>, as in ChunkIndex and Statistics.
std::map<uint16_t, uint64_t> parse_u16_u64_map(ByteParser& in) {
  uint32_t length = in.u32();
  if (length % 10 != 0 || length > in.remaining()) in.fail("bad Map<uint16, uint64> length");
  std::map<uint16_t, uint64_t> map;
  for (uint32_t i = 0; i < length / 10; ++i) {
    uint16_t key = in.u16();
    map[key] = in.u64();
  }
  return map;
}

}  // namespace

Header parse_header(ByteParser& in) {
  Header h;
  h.profile = in.string();
  h.library = in.string();
  return h;
}

Footer parse_footer(ByteParser& in) {
  Footer f;
  f.summary_start = in.u64();
  f.summary_offset_start = in.u64();
  f.summary_crc = in.u32();
  return f;
}

Schema parse_schema(ByteParser& in) {
  Schema s;
  s.id = in.u16();
  s.name = in.string();
  s.encoding = in.string();
  s.data = in.string();
  return s;
}

Channel parse_channel(ByteParser& in) {
  Channel c;
  c.id = in.u16();
  c.schema_id = in.u16();
  c.topic = in.string();
  c.message_encoding = in.string();
  c.metadata = in.string_map();
  return c;
}

Message parse_message(ByteParser& in) {
  Message m;
  m.channel_id = in.u16();
  m.sequence = in.u32();
  m.log_time_ns = in.u64();
  m.publish_time_ns = in.u64();
  m.size = in.remaining();
  m.data = in.bytes(m.size);
  return m;
}

ChunkHeader parse_chunk(ByteParser& in) {
  ChunkHeader c;
  c.start_ns = in.u64();
  c.end_ns = in.u64();
  c.uncompressed_size = in.u64();
  c.uncompressed_crc = in.u32();
  c.compression = in.string();
  c.records_size = in.u64();
  c.records = in.bytes(c.records_size);
  return c;
}

ChunkInfo parse_chunk_index(ByteParser& in) {
  ChunkInfo c;
  c.start_ns = in.u64();
  c.end_ns = in.u64();
  c.offset = in.u64();
  c.length = in.u64();
  c.message_index_offsets = parse_u16_u64_map(in);
  c.message_index_length = in.u64();
  c.compression = in.string();
  c.compressed_size = in.u64();
  c.uncompressed_size = in.u64();
  return c;
}

Statistics parse_statistics(ByteParser& in) {
  Statistics s;
  s.message_count = in.u64();
  s.schema_count = in.u16();
  s.channel_count = in.u32();
  s.attachment_count = in.u32();
  s.metadata_count = in.u32();
  s.chunk_count = in.u32();
  s.start_ns = in.u64();
  s.end_ns = in.u64();
  s.channel_message_counts = parse_u16_u64_map(in);
  return s;
}

Metadata parse_metadata(ByteParser& in) {
  Metadata m;
  m.name = in.string();
  m.entries = in.string_map();
  return m;
}

MetadataIndex parse_metadata_index(ByteParser& in) {
  MetadataIndex m;
  m.offset = in.u64();
  m.length = in.u64();
  m.name = in.string();
  return m;
}

SummaryOffset parse_summary_offset(ByteParser& in) {
  SummaryOffset s;
  s.group_opcode = in.u8();
  s.group_start = in.u64();
  s.group_length = in.u64();
  return s;
}

}  // namespace vpf::mcap
