#include "recorder/mcap/file_sink.h"

#include <cerrno>
#include <cstring>

#include "recorder/mcap/crc32.h"
#include "recorder/mcap/mcap_error.h"

namespace vpf::mcap {

FileSink::FileSink(const std::string& file) : path_(file), crc_state_(kCrc32Init) {
  file_ = std::fopen(file.c_str(), "wb");
  if (file_ == nullptr) {
    throw McapError(file, std::string("cannot open for writing: ") + std::strerror(errno));
  }
  // Chunks arrive as one large write each; the buffer only gathers the small records.
  std::setvbuf(file_, nullptr, _IOFBF, 64 * 1024);
}

FileSink::~FileSink() { abandon(); }

void FileSink::fail(const std::string& what) {
  error_ = what;
  throw McapError(path_, error_);
}

void FileSink::check_usable() const {
  if (!error_.empty()) throw McapError(path_, error_ + " (an earlier write failed)");
  if (file_ == nullptr) throw McapError(path_, "write after close");
}

void FileSink::put(const void* data, size_t size) {
  check_usable();
  if (size > 0 && std::fwrite(data, 1, size, file_) != size) {
    fail(std::string("write failed: ") + std::strerror(errno));
  }
  position_ += size;
}

void FileSink::write(const void* data, size_t size) {
  put(data, size);
  crc_state_ = crc32_update(crc_state_, data, size);
}

void FileSink::write_known_crc(const void* data, size_t size, uint32_t crc_of_data) {
  put(data, size);
  // crc_state_ is a running (not finalised) value; combine works on finalised CRCs.
  crc_state_ = crc32_final(crc32_combine(crc32_final(crc_state_), crc_of_data, size));
}

void FileSink::flush() {
  check_usable();
  if (std::fflush(file_) != 0) fail(std::string("write failed: ") + std::strerror(errno));
}

void FileSink::close() {
  flush();
  std::FILE* f = file_;
  file_ = nullptr;
  if (std::fclose(f) != 0) fail(std::string("close failed: ") + std::strerror(errno));
}

void FileSink::abandon() noexcept {
  if (file_ != nullptr) std::fclose(file_);
  file_ = nullptr;
}

uint32_t FileSink::crc() const { return crc32_final(crc_state_); }

void FileSink::restart_crc() { crc_state_ = kCrc32Init; }

}  // namespace vpf::mcap
