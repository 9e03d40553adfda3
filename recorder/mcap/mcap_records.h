#pragma once
// MCAP record layouts (mcap.dev/spec, major version 0): opcodes, the magic, and how each
// record we write or read is encoded and parsed. A record on disk is
//   <opcode: u8><content length: u64><content>
// and every integer is little-endian.

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "recorder/mcap/byte_buffer.h"
#include "recorder/mcap/byte_parser.h"
#include "recorder/mcap/mcap_types.h"

namespace vpf::mcap {

enum class Op : uint8_t {
  header = 0x01,
  footer = 0x02,
  schema = 0x03,
  channel = 0x04,
  message = 0x05,
  chunk = 0x06,
  message_index = 0x07,
  chunk_index = 0x08,
  attachment = 0x09,
  attachment_index = 0x0A,
  statistics = 0x0B,
  metadata = 0x0C,
  metadata_index = 0x0D,
  summary_offset = 0x0E,
  data_end = 0x0F,
};

// "Chunk", "Message", ... or "unknown (0x83)" — for error messages.
std::string op_name(uint8_t opcode);

inline constexpr uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
inline constexpr size_t kMagicSize = sizeof(kMagic);
inline constexpr size_t kRecordPrefixSize = 9;    // opcode + u64 length
inline constexpr size_t kFooterContentSize = 20;  // two u64 offsets + u32 CRC
inline constexpr size_t kFooterAndMagicSize = kRecordPrefixSize + kFooterContentSize + kMagicSize;
inline constexpr size_t kMessagePrefixSize = kRecordPrefixSize + 2 + 4 + 8 + 8;
// What precedes `records` inside a Chunk: 3 u64 + u32 CRC + compression string + u64 length.
inline size_t chunk_prefix_size(size_t compression_length) {
  return kRecordPrefixSize + 8 + 8 + 8 + 4 + 4 + compression_length + 8;
}

struct Header {
  std::string profile;
  std::string library;
};

struct Footer {
  uint64_t summary_start = 0;
  uint64_t summary_offset_start = 0;
  uint32_t summary_crc = 0;
};

// A Chunk's fields; `records` points into the record's bytes.
struct ChunkHeader {
  uint64_t start_ns = 0;
  uint64_t end_ns = 0;
  uint64_t uncompressed_size = 0;
  uint32_t uncompressed_crc = 0;
  std::string compression;
  const uint8_t* records = nullptr;
  uint64_t records_size = 0;
};

struct MetadataIndex {
  uint64_t offset = 0;
  uint64_t length = 0;
  std::string name;
};

struct SummaryOffset {
  uint8_t group_opcode = 0;
  uint64_t group_start = 0;
  uint64_t group_length = 0;
};

// Starts a record in `out` and returns where its length goes; end_record() fills it in.
size_t begin_record(ByteBuffer& out, Op op);
void end_record(ByteBuffer& out, size_t length_at);

void encode_header(ByteBuffer& out, const Header& header);
void encode_footer(ByteBuffer& out, const Footer& footer);
void encode_schema(ByteBuffer& out, const Schema& schema);
void encode_channel(ByteBuffer& out, const Channel& channel);
void encode_message_index(ByteBuffer& out, uint16_t channel_id,
                          const std::vector<std::pair<uint64_t, uint64_t>>& entries);
void encode_chunk_index(ByteBuffer& out, const ChunkInfo& chunk);
void encode_statistics(ByteBuffer& out, const Statistics& stats);
void encode_metadata(ByteBuffer& out, const Metadata& metadata);
void encode_metadata_index(ByteBuffer& out, const MetadataIndex& index);
void encode_summary_offset(ByteBuffer& out, const SummaryOffset& offset);
void encode_data_end(ByteBuffer& out, uint32_t data_section_crc);

// Each parser reads a record's content (after the 9-byte prefix) and ignores fields a newer
// writer may have appended, as the spec asks.
Header parse_header(ByteParser& in);
Footer parse_footer(ByteParser& in);
Schema parse_schema(ByteParser& in);
Channel parse_channel(ByteParser& in);
Message parse_message(ByteParser& in);
ChunkHeader parse_chunk(ByteParser& in);
ChunkInfo parse_chunk_index(ByteParser& in);
Statistics parse_statistics(ByteParser& in);
Metadata parse_metadata(ByteParser& in);
MetadataIndex parse_metadata_index(ByteParser& in);
SummaryOffset parse_summary_offset(ByteParser& in);

}  // namespace vpf::mcap
