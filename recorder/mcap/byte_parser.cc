#include "recorder/mcap/byte_parser.h"

#include "recorder/mcap/mcap_error.h"

namespace vpf::mcap {

ByteParser::ByteParser(const uint8_t* data, size_t size, const std::string& file, uint64_t record_offset,
                       const char* record)
    : data_(data), size_(size), file_(file), record_offset_(record_offset), record_(record) {}

void ByteParser::fail(const std::string& what) const {
  throw McapError(file_, std::string("malformed ") + record_ + " record" + at_offset(record_offset_) + ": " + what);
}

void ByteParser::need(uint64_t n) const {
  if (n > size_ - pos_) {
    fail("a field of " + std::to_string(n) + " bytes at byte " + std::to_string(pos_) + " runs past its end (" +
         std::to_string(size_) + " bytes)");
  }
}

uint8_t ByteParser::u8() {
  need(1);
  return data_[pos_++];
}

uint16_t ByteParser::u16() {
  need(2);
  pos_ += 2;
  return load_le<uint16_t>(data_ + pos_ - 2);
}

uint32_t ByteParser::u32() {
  need(4);
  pos_ += 4;
  return load_le<uint32_t>(data_ + pos_ - 4);
}

uint64_t ByteParser::u64() {
  need(8);
  pos_ += 8;
  return load_le<uint64_t>(data_ + pos_ - 8);
}

const uint8_t* ByteParser::bytes(uint64_t n) {
  need(n);
  const uint8_t* p = data_ + pos_;
  pos_ += n;
  return p;
}

std::string ByteParser::string() {
  uint32_t n = u32();
  const uint8_t* p = bytes(n);
  return std::string(reinterpret_cast<const char*>(p), n);
}

std::map<std::string, std::string> ByteParser::string_map() {
  uint32_t n = u32();
  need(n);
  size_t end = pos_ + n;
  std::map<std::string, std::string> map;
  while (pos_ < end) {
    std::string key = string();
    std::string value = string();
    if (pos_ > end) fail("a map entry runs past the map's byte length");
    map.emplace(std::move(key), std::move(value));
  }
  return map;
}

}  // namespace vpf::mcap
