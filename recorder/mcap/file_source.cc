#include "recorder/mcap/file_source.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "recorder/mcap/mcap_error.h"

namespace vpf::mcap {

FileSource::FileSource(const std::string& file) : path_(file) {
  fd_ = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw McapError(file, std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    int err = errno;
    ::close(fd_);
    throw McapError(file, std::string("cannot stat: ") + std::strerror(err));
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd_);
    throw McapError(file, "is a directory, not an MCAP file");
  }
  size_ = static_cast<uint64_t>(st.st_size);
}

FileSource::~FileSource() {
  if (fd_ >= 0) ::close(fd_);
}

size_t FileSource::read_some(uint64_t offset, size_t n, void* out) const {
  auto* dst = static_cast<uint8_t*>(out);
  size_t done = 0;
  while (done < n) {
    ssize_t got = ::pread(fd_, dst + done, n - done, static_cast<off_t>(offset + done));
    if (got < 0) {
      if (errno == EINTR) continue;
      throw McapError(path_, "read failed" + at_offset(offset + done) + ": " + std::strerror(errno));
    }
    if (got == 0) break;
    done += static_cast<size_t>(got);
  }
  return done;
}

void FileSource::read(uint64_t offset, size_t n, void* out, const std::string& what) const {
  size_t got = read_some(offset, n, out);
  if (got < n) throw McapError(path_, "truncated" + at_offset(offset + got) + " inside a " + what);
}

}  // namespace vpf::mcap
