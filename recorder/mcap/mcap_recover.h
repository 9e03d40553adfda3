#pragma once
// Repairs a recording that was cut short (process killed, disk full, power lost): the file
// is walked record by record from the start, every complete record (and every complete
// chunk whose CRC checks) is copied, the incomplete tail is dropped, and `fixed` is written
// as a valid, indexed MCAP file holding every complete message, ids and order unchanged.
// A complete file is copied whole (re-chunked, with a fresh summary).

#include <cstdint>
#include <optional>
#include <string>

#include "recorder/mcap/mcap_error.h"
#include "recorder/mcap/mcap_types.h"
#include "recorder/mcap/mcap_writer.h"

namespace vpf::mcap {

struct RecoverResult {
  uint64_t messages = 0;  // copied into `fixed`
  uint64_t chunks = 0;    // complete, CRC-valid chunks found in `broken`
  uint64_t schemas = 0;
  uint64_t channels = 0;
  uint64_t metadata = 0;
  uint64_t bytes_dropped = 0;   // the incomplete tail, corrupt chunks, records not copied
  uint64_t corrupt_chunks = 0;  // complete but failing their CRC (or decompression)
  std::string stopped_because;  // e.g. "truncated at offset 123456 inside a Chunk record ..."
};

// Throws McapError for an empty, unreadable or non-MCAP `broken` (bad magic), when `fixed`
// is `broken`, or when writing `fixed` fails. Chunks of `fixed` use the compression of the
// first chunk of `broken` unless `compression` says otherwise. Attachments are not copied.
RecoverResult recover(const std::string& broken, const std::string& fixed,
                      std::optional<Compression> compression = std::nullopt);

}  // namespace vpf::mcap
