#include "recorder/mcap/chunk_decoder.h"

#include <cstdio>

#include "recorder/mcap/crc32.h"
#include "recorder/mcap/mcap_error.h"

namespace vpf::mcap {
namespace {

std::string hex(uint32_t v) {
  char text[16];
  std::snprintf(text, sizeof(text), "0x%08X", v);
  return text;
}

}  // namespace

DecodedChunk ChunkDecoder::decode(const std::string& file, uint64_t offset, const uint8_t* content, uint64_t length,
                                  ByteBuffer& buffer) {
  ByteParser in(content, static_cast<size_t>(length), file, offset, "Chunk");
  DecodedChunk chunk;
  chunk.header = parse_chunk(in);
  const ChunkHeader& h = chunk.header;
  const std::string where = "Chunk record" + at_offset(offset);
  if (h.compression.empty()) {
    if (h.records_size != h.uncompressed_size) {
      throw McapError(file, "malformed " + where + ": uncompressed_size " + std::to_string(h.uncompressed_size) +
                                " but " + std::to_string(h.records_size) + " bytes of records");
    }
    chunk.records = h.records;
  } else {
    std::string problem =
        decompressor_.decompress(h.compression, h.records, h.records_size, h.uncompressed_size, buffer);
    if (!problem.empty()) throw McapError(file, "cannot decompress " + where + ": " + problem);
    chunk.records = buffer.data();
  }
  chunk.size = static_cast<size_t>(h.uncompressed_size);
  if (h.uncompressed_crc != 0) {
    uint32_t computed = crc32(chunk.records, chunk.size);
    if (computed != h.uncompressed_crc) {
      throw McapError(file, "CRC mismatch in " + where + " (stored " + hex(h.uncompressed_crc) + ", computed " +
                                hex(computed) + ")");
    }
  }
  return chunk;
}

}  // namespace vpf::mcap
