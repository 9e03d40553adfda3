#pragma once
// What `vpf bag info` prints about a recording, gathered in one call.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "recorder/mcap/mcap_error.h"
#include "recorder/mcap/mcap_types.h"

namespace vpf::mcap {

struct TopicInfo {
  uint16_t channel_id = 0;
  std::string topic;
  std::string message_encoding;  // "cdr"
  std::string schema_name;       // "" when the channel has no schema
  std::string schema_encoding;   // "omgidl"
  uint64_t message_count = 0;
};

struct McapInfo {
  std::string file;
  uint64_t file_size_bytes = 0;
  std::string profile;
  std::string library;
  bool indexed = false;  // the file has a summary (false: it was scanned)
  uint64_t message_count = 0;
  uint64_t start_ns = 0;  // earliest log time (0 without messages)
  uint64_t end_ns = 0;
  uint64_t duration_ns = 0;  // end_ns - start_ns
  uint32_t chunk_count = 0;
  std::map<std::string, uint32_t> chunks_by_compression;  // "" (none), "lz4", "zstd"
  uint64_t chunk_compressed_bytes = 0;
  uint64_t chunk_uncompressed_bytes = 0;
  uint32_t attachment_count = 0;
  std::vector<TopicInfo> topics;  // by channel id
  std::vector<Metadata> metadata;
};

// Opens `file` with McapReader (same errors) and summarises it.
McapInfo info(const std::string& file);

}  // namespace vpf::mcap
