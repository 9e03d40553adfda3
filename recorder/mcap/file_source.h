#pragma once
// Random-access reads from a file (pread): the reader and recover() ask for exact byte
// ranges and get an McapError naming the file and offset when the file ends early.
// pread rather than mmap, so a file that shrinks under us is an error, not a SIGBUS.

#include <cstddef>
#include <cstdint>
#include <string>

namespace vpf::mcap {

class FileSource {
 public:
  // Opens `file` read-only; throws McapError if it is missing, a directory or unreadable.
  explicit FileSource(const std::string& file);
  ~FileSource();
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;

  uint64_t size() const { return size_; }
  const std::string& path() const { return path_; }

  // Reads exactly `n` bytes at `offset`; a short file throws
  // "FILE: truncated at offset N inside a <what>" (what: e.g. "Chunk record").
  void read(uint64_t offset, size_t n, void* out, const std::string& what) const;
  // Reads up to `n` bytes; returns how many (fewer only at the end of the file).
  size_t read_some(uint64_t offset, size_t n, void* out) const;

 private:
  std::string path_;
  int fd_ = -1;
  uint64_t size_ = 0;
};

}  // namespace vpf::mcap
