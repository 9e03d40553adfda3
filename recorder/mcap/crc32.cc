#include "recorder/mcap/crc32.h"

#include <zlib.h>

namespace vpf::mcap {

// zlib's CRC-32 is MCAP's: same polynomial, same pre- and post-inversion, so zlib's value
// is our state inverted. zlib's is also faster than the slicing-by-16 code vpf had here
// (bench/micro_benchmarks.cc, BM_Crc32: 0.68-0.75x zlib on 12 KB and 1 MB).
uint32_t crc32_update(uint32_t state, const void* data, size_t size) {
  const uLong crc = ::crc32_z(crc32_final(state), static_cast<const Bytef*>(data), size);
  return crc32_final(static_cast<uint32_t>(crc));
}

uint32_t crc32_combine(uint32_t crc_a, uint32_t crc_b, uint64_t length_b) {
  return static_cast<uint32_t>(::crc32_combine64(crc_a, crc_b, static_cast<z_off64_t>(length_b)));
}

}  // namespace vpf::mcap
