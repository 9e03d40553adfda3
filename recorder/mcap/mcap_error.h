#pragma once
// The one error type of the MCAP layer. Every message starts with the file it is about and
// says what is wrong, with the byte offset where one applies, e.g.
//   "run.mcap: truncated at offset 123456 inside a Chunk record"
// so a command can print e.what() as its single error line.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace vpf::mcap {

class McapError : public std::runtime_error {
 public:
  McapError(const std::string& file, const std::string& what) : std::runtime_error(file + ": " + what), file_(file) {}

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

// "... at offset N" — one spelling for every message that points into a file.
inline std::string at_offset(uint64_t offset) { return " at offset " + std::to_string(offset); }

}  // namespace vpf::mcap
