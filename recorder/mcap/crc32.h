#pragma once
// CRC-32 as MCAP uses it (the zlib/PNG polynomial 0xEDB88320, reflected, init and final
// xor 0xFFFFFFFF), computed by zlib: every recorded byte passes through here.

#include <cstddef>
#include <cstdint>

namespace vpf::mcap {

// Streaming form: crc = crc32_update(kCrc32Init, ...) ...; value = crc32_final(crc).
constexpr uint32_t kCrc32Init = 0xFFFFFFFFu;
uint32_t crc32_update(uint32_t state, const void* data, size_t size);
inline uint32_t crc32_final(uint32_t state) { return state ^ 0xFFFFFFFFu; }

// One-shot CRC of a buffer.
inline uint32_t crc32(const void* data, size_t size) { return crc32_final(crc32_update(kCrc32Init, data, size)); }

// The CRC of A followed by B, from crc(A), crc(B) and len(B) (zlib's crc32_combine). The
// writer uses it to fold an uncompressed chunk, whose CRC it already has, into the
// data-section CRC without a second pass over its bytes.
uint32_t crc32_combine(uint32_t crc_a, uint32_t crc_b, uint64_t length_b);

}  // namespace vpf::mcap
