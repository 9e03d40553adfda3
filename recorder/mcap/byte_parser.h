#pragma once
// A bounds-checked little-endian cursor over one record's bytes. A field that would run
// past the record is a malformed file, never an out-of-bounds read: it throws McapError
// naming the file, the record and its offset.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

namespace vpf::mcap {

class ByteParser {
 public:
  // `file` and `record_offset` only feed error messages; `record` names the record type.
  ByteParser(const uint8_t* data, size_t size, const std::string& file, uint64_t record_offset, const char* record);

  uint8_t u8();
  uint16_t u16();
  uint32_t u32();
  uint64_t u64();
  std::string string();  // MCAP String (also uint32-length-prefixed Bytes)
  std::map<std::string, std::string> string_map();
  // Returns `n` bytes in place (valid as long as the underlying buffer).
  const uint8_t* bytes(uint64_t n);

  size_t remaining() const { return size_ - pos_; }
  size_t position() const { return pos_; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  void need(uint64_t n) const;

  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
  const std::string& file_;
  uint64_t record_offset_;
  const char* record_;
};

// Reads a little-endian integer from unaligned memory.
template <typename T>
T load_le(const uint8_t* p) {
  T v = 0;
  for (size_t i = 0; i < sizeof(T); ++i) v |= static_cast<T>(static_cast<T>(p[i]) << (8 * i));
  return v;
}

}  // namespace vpf::mcap
