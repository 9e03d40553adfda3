#pragma once
// Chunk compression: zstd frames and LZ4 frames, the two formats MCAP names. The
// contexts live as long as the object, so compressing chunk after chunk allocates nothing
// once the output buffer has grown to fit.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "recorder/mcap/byte_buffer.h"
#include "recorder/mcap/mcap_types.h"

namespace vpf::mcap {

class ChunkCompressor {
 public:
  // `level` 0 picks the fast default of each format (zstd 1, LZ4 default).
  ChunkCompressor(Compression compression, int level);
  ~ChunkCompressor();
  ChunkCompressor(const ChunkCompressor&) = delete;
  ChunkCompressor& operator=(const ChunkCompressor&) = delete;

  // Replaces `out` with the compressed form of [data, data + size). Only for lz4 and zstd.
  void compress(const uint8_t* data, size_t size, ByteBuffer& out);

 private:
  Compression compression_;
  int level_;
  void* context_ = nullptr;  // ZSTD_CCtx* or LZ4F_cctx*
};

class ChunkDecompressor {
 public:
  ChunkDecompressor() = default;
  ~ChunkDecompressor();
  ChunkDecompressor(const ChunkDecompressor&) = delete;
  ChunkDecompressor& operator=(const ChunkDecompressor&) = delete;

  // Replaces `out` with exactly `uncompressed_size` bytes decompressed from the chunk's
  // records. Returns an empty string on success, else what went wrong (the caller adds the
  // file and offset): unknown compression, corrupt data, or a size other than announced.
  std::string decompress(std::string_view compression, const uint8_t* data, size_t size, uint64_t uncompressed_size,
                         ByteBuffer& out);

 private:
  void* zstd_ = nullptr;  // ZSTD_DCtx*
  void* lz4_ = nullptr;   // LZ4F_dctx*
};

}  // namespace vpf::mcap
