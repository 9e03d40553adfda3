#pragma once
// A growable byte buffer that, unlike std::vector<uint8_t>, never zero-fills what it is
// about to overwrite, and keeps its capacity across clear(): the writer appends every
// message into one of these, so the steady state allocates nothing per message.
// Integers are appended little-endian, as MCAP stores them.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <string_view>

namespace vpf::mcap {

class ByteBuffer {
 public:
  const uint8_t* data() const { return data_.get(); }
  uint8_t* data() { return data_.get(); }
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  void clear() { size_ = 0; }

  void reserve(size_t capacity) {
    if (capacity <= capacity_) return;
    auto grown = std::make_unique_for_overwrite<uint8_t[]>(capacity);
    if (size_ > 0) std::memcpy(grown.get(), data_.get(), size_);
    data_ = std::move(grown);
    capacity_ = capacity;
  }
  // Makes the size `n`; bytes past the old size are left uninitialised for the caller to fill.
  void resize(size_t n) {
    if (n > capacity_) reserve(std::max(n, capacity_ * 2));
    size_ = n;
  }
  // Grows by `n` bytes and returns where they start.
  uint8_t* extend(size_t n) {
    size_t old = size_;
    resize(size_ + n);
    return data_.get() + old;
  }

  void append(const void* bytes, size_t n) {
    if (n > 0) std::memcpy(extend(n), bytes, n);
  }
  void put_u8(uint8_t v) { *extend(1) = v; }
  void put_u16(uint16_t v) { put_le(v); }
  void put_u32(uint32_t v) { put_le(v); }
  void put_u64(uint64_t v) { put_le(v); }
  // MCAP String and uint32-length-prefixed Bytes.
  void put_string(std::string_view s) {
    put_u32(static_cast<uint32_t>(s.size()));
    append(s.data(), s.size());
  }
  // MCAP Map<string, string>: a uint32 byte length, then key/value strings.
  void put_string_map(const std::map<std::string, std::string>& map) {
    size_t length_at = size_;
    put_u32(0);
    for (const auto& [key, value] : map) {
      put_string(key);
      put_string(value);
    }
    patch_u32(length_at, static_cast<uint32_t>(size_ - length_at - 4));
  }

  void patch_u32(size_t at, uint32_t v) { store_le(data_.get() + at, v); }
  void patch_u64(size_t at, uint64_t v) { store_le(data_.get() + at, v); }

  template <typename T>
  static void store_le(uint8_t* out, T v) {
    for (size_t i = 0; i < sizeof(T); ++i) out[i] = static_cast<uint8_t>(v >> (8 * i));
  }

 private:
  template <typename T>
  void put_le(T v) {
    store_le(extend(sizeof(T)), v);
  }

  std::unique_ptr<uint8_t[]> data_;
  size_t size_ = 0;
  size_t capacity_ = 0;
};

}  // namespace vpf::mcap
