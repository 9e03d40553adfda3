// McapReader::index_linearly: for files without a summary (or with messages outside
// chunks), one pass over the data section finds what a summary would have listed.
#include "recorder/mcap/mcap_error.h"
#include "recorder/mcap/mcap_reader.h"
#include "recorder/mcap/record_scanner.h"

namespace vpf::mcap {

void McapReader::index_linearly(uint64_t end) {
  const std::string& file = source_.path();
  RecordScanner scanner(source_, data_start_, end);
  Statistics stats;
  std::vector<Unit> runs;  // Message records outside chunks, grouped while consecutive
  ByteBuffer decompressed;
  RawRecord rec;
  bool data_end = false;

  auto read_inner = [&](uint8_t op, const uint8_t* body, uint64_t length, uint64_t offset) {
    ByteParser in(body, static_cast<size_t>(length), file, offset, op_name(op).c_str());
    if (op == static_cast<uint8_t>(Op::schema)) register_schema(parse_schema(in));
    if (op == static_cast<uint8_t>(Op::channel)) register_channel(parse_channel(in));
    if (op == static_cast<uint8_t>(Op::message)) {
      Message m = parse_message(in);
      note_message_stats(stats, m.channel_id, m.log_time_ns);
      return m.log_time_ns;
    }
    return uint64_t{0};
  };

  while (!data_end && scanner.next(rec)) {
    switch (static_cast<Op>(rec.opcode)) {
      case Op::message: {
        uint64_t t = read_inner(rec.opcode, rec.content, rec.length, rec.offset);
        Unit* run = runs.empty() ? nullptr : &runs.back();
        if (run != nullptr && run->offset + run->length == rec.offset) {
          run->length += kRecordPrefixSize + rec.length;
          run->start_ns = std::min(run->start_ns, t);
          run->end_ns = std::max(run->end_ns, t);
        } else {
          runs.push_back(Unit{rec.offset, kRecordPrefixSize + rec.length, false, t, t, nullptr});
        }
        break;
      }
      case Op::chunk: {
        DecodedChunk c = decoder_.decode(file, rec.offset, rec.content, rec.length, decompressed);
        size_t walked = walk_records(c.records, c.size, [&](uint8_t op, const uint8_t* body, uint64_t length, size_t) {
          read_inner(op, body, length, rec.offset);
        });
        if (walked != c.size) {
          throw McapError(file,
                          "malformed Chunk record" + at_offset(rec.offset) + ": a record inside it runs past its end");
        }
        ChunkInfo info;
        info.start_ns = c.header.start_ns;
        info.end_ns = c.header.end_ns;
        info.offset = rec.offset;
        info.length = kRecordPrefixSize + rec.length;
        info.compression = c.header.compression;
        info.compressed_size = c.header.records_size;
        info.uncompressed_size = c.header.uncompressed_size;
        chunks_.push_back(std::move(info));
        break;
      }
      case Op::schema:
      case Op::channel:
        read_inner(rec.opcode, rec.content, rec.length, rec.offset);
        break;
      case Op::metadata: {
        ByteParser in(rec.content, static_cast<size_t>(rec.length), file, rec.offset, "Metadata");
        metadata_indexes_.push_back(MetadataIndex{rec.offset, kRecordPrefixSize + rec.length, parse_metadata(in).name});
        break;
      }
      case Op::attachment:
        ++stats.attachment_count;
        break;
      case Op::data_end:
      case Op::footer:
        data_end = true;
        break;
      default:
        break;  // MessageIndex and records this reader does not know
    }
  }
  if (!data_end && !scanner.stop_reason().empty()) {
    throw McapError(file, "malformed data section: " + scanner.stop_reason());
  }

  if (!stats_) {
    stats.schema_count = static_cast<uint32_t>(schemas_.size());
    stats.channel_count = static_cast<uint32_t>(channels_.size());
    stats.metadata_count = static_cast<uint32_t>(metadata_indexes_.size());
    stats.chunk_count = static_cast<uint32_t>(chunks_.size());
    stats_ = stats;
  }
  for (const ChunkInfo& chunk : chunks_) {
    units_.push_back(Unit{chunk.offset, chunk.length, true, chunk.start_ns, chunk.end_ns, &chunk});
  }
  units_.insert(units_.end(), runs.begin(), runs.end());
  std::sort(units_.begin(), units_.end(), [](const Unit& a, const Unit& b) { return a.offset < b.offset; });
}

}  // namespace vpf::mcap
