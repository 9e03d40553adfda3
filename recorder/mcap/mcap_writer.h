#pragma once
// Writes an indexed MCAP file (mcap.dev/spec): Header, then Schema and Channel records
// as they are added, messages batched into Chunk records (optionally lz4/zstd compressed,
// CRC-32 of the uncompressed records) each followed by one MessageIndex per channel, and
// on close() the DataEnd (data-section CRC), the summary (Schemas, Channels, Statistics,
// ChunkIndexes, MetadataIndexes), SummaryOffsets, the Footer (summary CRC) and the magic.
//
// Durability: messages sit in memory until their chunk is written. flush() writes the
// open chunk however small and hands the file to the OS, so a process killed right after
// (kill -9) leaves every flushed message on disk, where recover() finds it. A recorder
// calls flush() at least once per second.
//
// Errors: every write is checked. A failure (e.g. a full disk) throws McapError naming the
// file and strerror; the writer is then "failed": writes throw again, close() and the
// destructor do nothing more, and what was flushed before stays recoverable.
//
// Not thread-safe: one thread writes (the recorder serialises its DDS callbacks).

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "recorder/mcap/byte_buffer.h"
#include "recorder/mcap/chunk_builder.h"
#include "recorder/mcap/compression.h"
#include "recorder/mcap/file_sink.h"
#include "recorder/mcap/mcap_error.h"
#include "recorder/mcap/mcap_records.h"
#include "recorder/mcap/mcap_types.h"

namespace vpf::mcap {

struct WriterOptions {
  Compression compression = Compression::none;
  // A chunk is written once its uncompressed records reach this size (or on flush()).
  uint64_t chunk_size_bytes = 4 << 20;
  std::string profile = "";  // no well-known MCAP profile: we are not ROS
  std::string library = "vpf";
  int compression_level = 0;  // 0: the fast default (zstd 1, lz4 default)
};

class McapWriter {
 public:
  // Creates (or truncates) `file` and writes the magic and Header; throws McapError.
  McapWriter(const std::string& file, const WriterOptions& options = {});
  // Closes the file if close() was not called; errors are swallowed (call close() to see them).
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Returns the id (1, 2, ...) of a new schema, or of an identical one added before.
  uint16_t add_schema(const std::string& name, const std::string& encoding, std::string_view data);
  // Returns the id (1, 2, ...) of a new channel, or of an identical one added before.
  // schema_id 0 means "no schema"; any other must come from add_schema().
  uint16_t add_channel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                       const std::map<std::string, std::string>& metadata = {});
  // For copying a file (recover): keeps the record's own id. Throws if the id is taken by
  // a different schema/channel, or (channel) its schema is unknown.
  void add_schema_with_id(const Schema& schema);
  void add_channel_with_id(const Channel& channel);

  // Appends one message to the open chunk (copies `data`); writes the chunk when full.
  void write_message(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns, uint64_t publish_time_ns,
                     const uint8_t* data, size_t size);
  void write_message(const Message& m) {
    write_message(m.channel_id, m.sequence, m.log_time_ns, m.publish_time_ns, m.data, m.size);
  }
  void write_metadata(const std::string& name, const std::map<std::string, std::string>& entries);

  void flush();
  // Writes the summary and closes the file. A no-op once closed or failed.
  void close();

  uint64_t message_count() const { return stats_.message_count; }
  // Bytes handed to the file so far (messages still in the open chunk are not counted).
  uint64_t bytes_written() const { return sink_.position(); }
  const std::string& file() const { return sink_.path(); }

 private:
  void check_writable() const;
  void write_chunk();
  void write_summary();
  void write_record_buffer();  // scratch_ -> file

  WriterOptions options_;
  FileSink sink_;
  ChunkCompressor compressor_;
  ChunkBuilder chunk_;
  ByteBuffer compressed_;
  ByteBuffer scratch_;  // small records being encoded
  std::map<uint16_t, Schema> schemas_;
  std::map<uint16_t, Channel> channels_;
  std::vector<ChunkInfo> chunk_indexes_;
  std::vector<MetadataIndex> metadata_indexes_;
  Statistics stats_;              // channel_message_counts is filled from counts_ at close
  std::vector<uint64_t> counts_;  // messages by channel id
  bool closed_ = false;
};

}  // namespace vpf::mcap
