#include "recorder/mcap/compression.h"

#include <lz4frame.h>
#include <zstd.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "pipeline/demand.h"

namespace vpf::mcap {
namespace {

// What the zstd frames in [data, data + size) decompress to, from their headers; UNKNOWN
// when a frame does not say, ERROR when the bytes are not zstd frames.
unsigned long long zstd_content_size(const uint8_t* data, size_t size) {
  unsigned long long total = 0;
  bool unknown = false;
  while (size > 0) {
    unsigned long long frame = ZSTD_getFrameContentSize(data, size);
    if (frame == ZSTD_CONTENTSIZE_ERROR) return ZSTD_CONTENTSIZE_ERROR;
    if (frame == ZSTD_CONTENTSIZE_UNKNOWN) {
      unknown = true;
    } else {
      total += frame;
    }
    size_t used = ZSTD_findFrameCompressedSize(data, size);
    if (ZSTD_isError(used) || used == 0) return ZSTD_CONTENTSIZE_ERROR;
    data += used;
    size -= used;
  }
  return unknown ? ZSTD_CONTENTSIZE_UNKNOWN : total;
}

}  // namespace

std::string_view compression_name(Compression compression) {
  switch (compression) {
    case Compression::none:
      return "";
    case Compression::lz4:
      return "lz4";
    case Compression::zstd:
      return "zstd";
  }
  VPF_DEMAND(false, "every Compression value has a name");
  return "";
}

Compression compression_from_name(std::string_view name) {
  if (name.empty() || name == "none") return Compression::none;
  if (name == "lz4") return Compression::lz4;
  if (name == "zstd") return Compression::zstd;
  throw std::invalid_argument("unknown compression '" + std::string(name) + "' (expected none, lz4 or zstd)");
}

ChunkCompressor::ChunkCompressor(Compression compression, int level) : compression_(compression), level_(level) {
  if (compression == Compression::zstd) {
    context_ = ZSTD_createCCtx();
    if (level_ == 0) level_ = 1;  // ~400 MB/s on one core, close to level 3's ratio on images
  } else if (compression == Compression::lz4) {
    LZ4F_cctx* cctx = nullptr;
    if (!LZ4F_isError(LZ4F_createCompressionContext(&cctx, LZ4F_VERSION))) context_ = cctx;
  } else {
    return;
  }
  if (context_ == nullptr) throw std::bad_alloc();
}

ChunkCompressor::~ChunkCompressor() {
  if (compression_ == Compression::zstd) ZSTD_freeCCtx(static_cast<ZSTD_CCtx*>(context_));
  if (compression_ == Compression::lz4) {
    LZ4F_freeCompressionContext(static_cast<LZ4F_cctx*>(context_));
  }
}

void ChunkCompressor::compress(const uint8_t* data, size_t size, ByteBuffer& out) {
  size_t written = 0;
  if (compression_ == Compression::zstd) {
    out.resize(ZSTD_compressBound(size));
    written = ZSTD_compressCCtx(static_cast<ZSTD_CCtx*>(context_), out.data(), out.size(), data, size, level_);
    if (ZSTD_isError(written)) {
      throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(written));
    }
  } else {
    // Independent 4 MB blocks, no block checksums: the simplest frames every LZ4 reader
    // (including the pure-JS ones) understands; MCAP's own CRC covers the content.
    LZ4F_preferences_t prefs{};
    prefs.frameInfo.blockSizeID = LZ4F_max4MB;
    prefs.frameInfo.blockMode = LZ4F_blockIndependent;
    prefs.frameInfo.contentSize = size;
    prefs.compressionLevel = level_;
    out.resize(LZ4F_compressFrameBound(size, &prefs));
    auto* cctx = static_cast<LZ4F_cctx*>(context_);
    size_t n = LZ4F_compressBegin(cctx, out.data(), out.size(), &prefs);
    if (!LZ4F_isError(n)) {
      written = n;
      n = LZ4F_compressUpdate(cctx, out.data() + written, out.size() - written, data, size, nullptr);
    }
    if (!LZ4F_isError(n)) {
      written += n;
      n = LZ4F_compressEnd(cctx, out.data() + written, out.size() - written, nullptr);
      written += n;
    }
    if (LZ4F_isError(n)) throw std::runtime_error(std::string("lz4: ") + LZ4F_getErrorName(n));
  }
  out.resize(written);
}

ChunkDecompressor::~ChunkDecompressor() {
  ZSTD_freeDCtx(static_cast<ZSTD_DCtx*>(zstd_));
  LZ4F_freeDecompressionContext(static_cast<LZ4F_dctx*>(lz4_));
}

std::string ChunkDecompressor::decompress(std::string_view compression, const uint8_t* data, size_t size,
                                          uint64_t uncompressed_size, ByteBuffer& out) {
  // Sizes are checked against what the compressed bytes can hold before anything is
  // allocated, so a corrupt size field is an error message, not a huge allocation.
  if (compression.empty()) {
    if (size != uncompressed_size) return "stored size differs from the uncompressed size";
    out.resize(size);
    std::memcpy(out.data(), data, size);
    return {};
  }
  if (compression == "zstd") {
    unsigned long long frames = zstd_content_size(data, size);
    if (frames == ZSTD_CONTENTSIZE_ERROR) return "zstd: not a sequence of zstd frames";
    if (frames != ZSTD_CONTENTSIZE_UNKNOWN && frames != uncompressed_size) {
      return "zstd frames hold " + std::to_string(frames) + " bytes, not " + std::to_string(uncompressed_size);
    }
    if (frames == ZSTD_CONTENTSIZE_UNKNOWN && uncompressed_size > (uint64_t{1} << 32)) {
      return "implausible uncompressed size " + std::to_string(uncompressed_size);
    }
    out.resize(uncompressed_size);
    if (zstd_ == nullptr) zstd_ = ZSTD_createDCtx();
    size_t n = ZSTD_decompressDCtx(static_cast<ZSTD_DCtx*>(zstd_), out.data(), out.size(), data, size);
    if (ZSTD_isError(n)) return std::string("zstd: ") + ZSTD_getErrorName(n);
    if (n != uncompressed_size) return "zstd data decompresses to " + std::to_string(n) + " bytes";
    return {};
  }
  if (compression == "lz4") {
    // LZ4 cannot compress better than 255:1 (plus a little frame overhead).
    if (uncompressed_size > 256 * static_cast<uint64_t>(size) + 65536) {
      return "implausible uncompressed size " + std::to_string(uncompressed_size) + " for " + std::to_string(size) +
             " bytes of lz4";
    }
    out.resize(uncompressed_size);
    if (lz4_ == nullptr) {
      LZ4F_dctx* dctx = nullptr;
      if (LZ4F_isError(LZ4F_createDecompressionContext(&dctx, LZ4F_VERSION))) {
        throw std::bad_alloc();
      }
      lz4_ = dctx;
    }
    auto* dctx = static_cast<LZ4F_dctx*>(lz4_);
    LZ4F_resetDecompressionContext(dctx);
    size_t in_pos = 0;
    size_t out_pos = 0;
    size_t hint = 1;
    while (hint != 0 && in_pos < size) {
      size_t in_n = size - in_pos;
      size_t out_n = out.size() - out_pos;
      hint = LZ4F_decompress(dctx, out.data() + out_pos, &out_n, data + in_pos, &in_n, nullptr);
      if (LZ4F_isError(hint)) return std::string("lz4: ") + LZ4F_getErrorName(hint);
      in_pos += in_n;
      out_pos += out_n;
      if (in_n == 0 && out_n == 0) break;  // no progress: output full or input exhausted
    }
    if (hint != 0) return "lz4 frame is incomplete";
    if (out_pos != uncompressed_size) {
      return "lz4 data decompresses to " + std::to_string(out_pos) + " bytes";
    }
    return {};
  }
  return "unsupported compression '" + std::string(compression) + "'";
}

}  // namespace vpf::mcap
