#pragma once
// The writer's output file: every byte goes through write(), which checks for errors
// (a full disk, an I/O error) and keeps the running CRC and offset MCAP needs. After the
// first failure the sink is "failed": every later call throws the same error again, and
// abandon() releases the file without throwing.

#include <cstdint>
#include <cstdio>
#include <string>

namespace vpf::mcap {

class FileSink {
 public:
  // Creates or truncates `file`; throws McapError when it cannot be opened.
  explicit FileSink(const std::string& file);
  ~FileSink();
  FileSink(const FileSink&) = delete;
  FileSink& operator=(const FileSink&) = delete;

  void write(const void* data, size_t size);
  // Same as write(), for bytes whose CRC-32 (`crc_of_data`) the caller already computed.
  void write_known_crc(const void* data, size_t size, uint32_t crc_of_data);
  // Hands everything written so far to the OS (fflush): it survives the process being killed.
  void flush();
  // Flushes and closes; throws on failure. After close() or abandon() nothing may be written.
  void close();
  // Closes without reporting errors (after a failure, or from a destructor).
  void abandon() noexcept;

  uint64_t position() const { return position_; }
  // CRC-32 of every byte written since the last restart_crc() (or since opening).
  uint32_t crc() const;
  void restart_crc();

  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  bool is_open() const { return file_ != nullptr; }
  const std::string& path() const { return path_; }

 private:
  void put(const void* data, size_t size);
  [[noreturn]] void fail(const std::string& what);
  void check_usable() const;

  std::string path_;
  std::FILE* file_ = nullptr;
  uint64_t position_ = 0;
  uint32_t crc_state_;
  std::string error_;  // the first failure, repeated by every later call
};

}  // namespace vpf::mcap
