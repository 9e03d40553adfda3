#include "recorder/mcap/crc32.h"

#include <array>
#include <bit>
#include <cstring>

namespace vpf::mcap {
namespace {

constexpr uint32_t kPolynomial = 0xEDB88320u;

// tables[k][b]: the CRC of byte b followed by k zero bytes.
using Tables = std::array<std::array<uint32_t, 256>, 16>;

constexpr Tables make_tables() {
  Tables t{};
  for (uint32_t b = 0; b < 256; ++b) {
    uint32_t c = b;
    for (int i = 0; i < 8; ++i) c = (c & 1) ? (c >> 1) ^ kPolynomial : c >> 1;
    t[0][b] = c;
  }
  for (size_t k = 1; k < 16; ++k) {
    for (uint32_t b = 0; b < 256; ++b) t[k][b] = (t[k - 1][b] >> 8) ^ t[0][t[k - 1][b] & 0xFF];
  }
  return t;
}

constexpr Tables kTables = make_tables();

// Multiplication in GF(2)[x] modulo the polynomial, on reflected values.
uint32_t multiply_mod(uint32_t a, uint32_t b) {
  uint32_t product = 0;
  uint32_t m = 1u << 31;
  for (;;) {
    if (a & m) {
      product ^= b;
      if ((a & (m - 1)) == 0) break;
    }
    m >>= 1;
    b = (b & 1) ? (b >> 1) ^ kPolynomial : b >> 1;
  }
  return product;
}

// x^(8 * n) modulo the polynomial: the operator that appends n zero bytes.
uint32_t x_pow_8n(uint64_t n) {
  uint32_t result = 1u << 31;  // x^0
  uint32_t power = 1u << 23;   // x^8
  while (n != 0) {
    if (n & 1) result = multiply_mod(power, result);
    power = multiply_mod(power, power);
    n >>= 1;
  }
  return result;
}

}  // namespace

uint32_t crc32_update(uint32_t state, const void* data, size_t size) {
  const auto* p = static_cast<const uint8_t*>(data);
  uint32_t c = state;
  while (size >= 16) {
    uint32_t w[4];
    std::memcpy(w, p, 16);  // little-endian hosts only (x86-64, arm64)
    w[0] ^= c;
    c = kTables[15][w[0] & 0xFF] ^ kTables[14][(w[0] >> 8) & 0xFF] ^
        kTables[13][(w[0] >> 16) & 0xFF] ^ kTables[12][w[0] >> 24] ^
        kTables[11][w[1] & 0xFF] ^ kTables[10][(w[1] >> 8) & 0xFF] ^
        kTables[9][(w[1] >> 16) & 0xFF] ^ kTables[8][w[1] >> 24] ^
        kTables[7][w[2] & 0xFF] ^ kTables[6][(w[2] >> 8) & 0xFF] ^
        kTables[5][(w[2] >> 16) & 0xFF] ^ kTables[4][w[2] >> 24] ^
        kTables[3][w[3] & 0xFF] ^ kTables[2][(w[3] >> 8) & 0xFF] ^
        kTables[1][(w[3] >> 16) & 0xFF] ^ kTables[0][w[3] >> 24];
    p += 16;
    size -= 16;
  }
  while (size-- > 0) c = (c >> 8) ^ kTables[0][(c ^ *p++) & 0xFF];
  return c;
}

uint32_t crc32_combine(uint32_t crc_a, uint32_t crc_b, uint64_t length_b) {
  return multiply_mod(x_pow_8n(length_b), crc_a) ^ crc_b;
}

static_assert(std::endian::native == std::endian::little, "crc32_update assumes little-endian");

}  // namespace vpf::mcap
