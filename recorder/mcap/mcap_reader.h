#pragma once
// Reads an MCAP file. Opening checks the magic at both ends and the Footer, then reads
// the summary (Schemas, Channels, Statistics, ChunkIndexes, MetadataIndexes; summary CRC
// checked when stored). A file without a summary is indexed by one linear scan instead.
// A file cut short (no closing magic) is refused: recover() repairs it.
//
// for_each_message() reads chunk by chunk, decompresses lz4/zstd, checks each chunk's CRC
// when stored, and delivers messages in log-time order: chunks whose time ranges overlap
// are merged; equal log times keep file order. Only chunks that overlap one another are in
// memory at once. Any malformed or corrupt byte it meets throws McapError (file + offset).

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "recorder/mcap/chunk_decoder.h"
#include "recorder/mcap/file_source.h"
#include "recorder/mcap/mcap_error.h"
#include "recorder/mcap/mcap_records.h"
#include "recorder/mcap/mcap_types.h"

namespace vpf::mcap {

class McapReader {
 public:
  explicit McapReader(const std::string& file);
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  const std::string& file() const { return source_.path(); }
  uint64_t file_size_bytes() const { return source_.size(); }
  const std::string& profile() const { return header_.profile; }
  const std::string& library() const { return header_.library; }
  // False when the file had no summary and was indexed by a linear scan.
  bool has_summary() const { return has_summary_; }

  const std::map<uint16_t, Schema>& schemas() const { return schemas_; }
  const std::map<uint16_t, Channel>& channels() const { return channels_; }
  const std::vector<ChunkInfo>& chunks() const { return chunks_; }
  // Reads every Metadata record.
  std::vector<Metadata> metadata();
  // From the Statistics record (or counted, when the file has none) plus chunk totals.
  Statistics statistics();

  // Calls on_message for every message that passes `filter`, in log-time order. The
  // message's bytes are valid only during the call.
  void for_each_message(const std::function<void(const Message&)>& on_message, const ReadFilter& filter = {});

 private:
  // A block of records read in one go: a Chunk, or a run of Message records outside chunks.
  struct Unit {
    uint64_t offset = 0;  // of the Chunk record, or of the run's first Message
    uint64_t length = 0;  // of the Chunk record, or of the whole run
    bool is_chunk = true;
    uint64_t start_ns = 0;
    uint64_t end_ns = 0;
    const ChunkInfo* chunk = nullptr;  // for chunks
  };
  struct Cursor;

  void read_summary(const Footer& footer, uint64_t footer_offset);
  void index_linearly(uint64_t end);
  void note_message_stats(Statistics& stats, uint16_t channel_id, uint64_t log_time_ns);
  void register_schema(Schema schema);
  void register_channel(Channel channel);
  // Loads a unit's records into a cursor holding the messages that pass the filter.
  void load(const Unit& unit, size_t order, const std::vector<bool>& wanted, const ReadFilter& filter, Cursor& cursor);

  FileSource source_;
  Header header_;
  uint64_t data_start_ = 0;  // just past the Header
  bool has_summary_ = false;
  std::map<uint16_t, Schema> schemas_;
  std::map<uint16_t, Channel> channels_;
  std::vector<ChunkInfo> chunks_;
  std::vector<MetadataIndex> metadata_indexes_;
  std::optional<Statistics> stats_;
  std::vector<Unit> units_;  // in file order
  ChunkDecoder decoder_;
  std::vector<std::unique_ptr<ByteBuffer>> spare_buffers_;
};

}  // namespace vpf::mcap
