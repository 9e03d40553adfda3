#pragma once
// The plain structs that cross the MCAP layer: what a file holds (schemas, channels,
// messages, metadata) and what is known about it (chunk index, statistics). They mirror
// the MCAP records (mcap.dev/spec) with units in names; nothing here knows about DDS.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <string_view>

namespace vpf::mcap {

// How chunks are compressed. The names in the file are "", "lz4" (LZ4 frame) and "zstd".
enum class Compression { none, lz4, zstd };

std::string_view compression_name(Compression compression);
// Accepts "none" as well as "" for no compression; throws std::invalid_argument otherwise.
Compression compression_from_name(std::string_view name);

// A message type description; `data` holds the schema bytes (for us: OMG IDL text).
struct Schema {
  uint16_t id = 0;
  std::string name;      // e.g. "vpf::Observation"
  std::string encoding;  // e.g. "omgidl"
  std::string data;
};

// One stream of messages on a topic; schema_id 0 means "no schema".
struct Channel {
  uint16_t id = 0;
  uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;  // e.g. "cdr"
  std::map<std::string, std::string> metadata;
};

// One recorded message. `data` points into the reader's buffer and is valid only during
// the callback that receives it; copy what you keep.
struct Message {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time_ns = 0;      // when the recorder received it
  uint64_t publish_time_ns = 0;  // when the publisher sent it
  const uint8_t* data = nullptr;
  size_t size = 0;
};

// A named set of key/value pairs stored with the recording (e.g. the run's configuration).
struct Metadata {
  std::string name;
  std::map<std::string, std::string> entries;
};

// Where one chunk lies and what it holds (the ChunkIndex record).
struct ChunkInfo {
  uint64_t start_ns = 0;                               // earliest log time in the chunk
  uint64_t end_ns = 0;                                 // latest log time in the chunk
  uint64_t offset = 0;                                 // of the Chunk record (its opcode) from the start of the file
  uint64_t length = 0;                                 // of the whole Chunk record, opcode and length prefix included
  std::map<uint16_t, uint64_t> message_index_offsets;  // channel -> MessageIndex record offset
  uint64_t message_index_length = 0;
  std::string compression;  // "", "lz4", "zstd"
  uint64_t compressed_size = 0;
  uint64_t uncompressed_size = 0;
};

// What a file holds, in numbers (the Statistics record plus totals over the chunk index).
struct Statistics {
  uint64_t message_count = 0;
  uint32_t schema_count = 0;
  uint32_t channel_count = 0;
  uint32_t attachment_count = 0;
  uint32_t metadata_count = 0;
  uint32_t chunk_count = 0;
  uint64_t start_ns = 0;  // earliest log time; 0 when there are no messages
  uint64_t end_ns = 0;    // latest log time; 0 when there are no messages
  std::map<uint16_t, uint64_t> channel_message_counts;
  std::map<std::string, uint32_t> chunks_by_compression;  // "" -> n, "zstd" -> m
  uint64_t chunk_compressed_bytes = 0;
  uint64_t chunk_uncompressed_bytes = 0;
};

// Which messages McapReader::for_each_message delivers. Empty sets mean "all channels";
// a message passes when its channel is in channel_ids OR its topic is in topics, and its
// log time lies in [start_ns, end_ns] (both ends included).
struct ReadFilter {
  std::set<uint16_t> channel_ids;
  std::set<std::string> topics;
  uint64_t start_ns = 0;
  uint64_t end_ns = std::numeric_limits<uint64_t>::max();
};

}  // namespace vpf::mcap
