#pragma once
// Turns a Chunk record's content into its uncompressed records: parses the fields,
// decompresses (lz4/zstd) and checks the CRC-32 when the writer stored one. Shared by the
// reader and recover(). Also walks the records inside a chunk.

#include <cstddef>
#include <cstdint>
#include <string>

#include "recorder/mcap/byte_buffer.h"
#include "recorder/mcap/byte_parser.h"
#include "recorder/mcap/compression.h"
#include "recorder/mcap/mcap_records.h"

namespace vpf::mcap {

struct DecodedChunk {
  ChunkHeader header;
  const uint8_t* records = nullptr;  // into the record's content (uncompressed) or the buffer
  size_t size = 0;
};

class ChunkDecoder {
 public:
  // `content` is the Chunk record after its 9-byte prefix; `offset` is the record's offset
  // (for errors). Throws McapError for a malformed record, a compression error or a CRC
  // mismatch. The result points into `content` or `buffer`.
  DecodedChunk decode(const std::string& file, uint64_t offset, const uint8_t* content, uint64_t length,
                      ByteBuffer& buffer);

 private:
  ChunkDecompressor decompressor_;
};

// Calls on_record(opcode, content, content_length, position) for every record in
// [data, data + size), where position is the record's offset within `data`. Returns the
// number of bytes walked: `size` when every record was complete, less where one is not.
template <typename OnRecord>
size_t walk_records(const uint8_t* data, size_t size, const OnRecord& on_record) {
  size_t pos = 0;
  while (size - pos >= kRecordPrefixSize) {
    uint64_t length = load_le<uint64_t>(data + pos + 1);
    if (length > size - pos - kRecordPrefixSize) break;
    on_record(data[pos], data + pos + kRecordPrefixSize, length, pos);
    pos += kRecordPrefixSize + length;
  }
  return pos;
}

}  // namespace vpf::mcap
