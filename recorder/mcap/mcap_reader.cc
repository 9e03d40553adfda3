#include "recorder/mcap/mcap_reader.h"

#include <algorithm>
#include <cstring>

#include "recorder/mcap/crc32.h"
#include "recorder/mcap/mcap_error.h"
#include "recorder/mcap/record_scanner.h"

namespace vpf::mcap {
namespace {

const char* const kCutShort = " (the recording was cut short; recover() can repair it)";

}  // namespace

McapReader::McapReader(const std::string& file) : source_(file) {
  const uint64_t size = source_.size();
  if (size == 0) throw McapError(file, "empty file (0 bytes), not an MCAP file");
  uint8_t magic[kMagicSize];
  size_t got = source_.read_some(0, kMagicSize, magic);
  // A few bytes that begin like the magic are a cut-short MCAP file; anything else is not one.
  if (got < 5 || std::memcmp(magic, kMagic, got) != 0) {
    throw McapError(file, "not an MCAP file (bad magic at offset 0)");
  }
  if (got < kMagicSize) {
    throw McapError(file, "truncated" + at_offset(got) + " inside the leading magic" + kCutShort);
  }

  RecordScanner scanner(source_, kMagicSize, size);
  RawRecord record;
  if (!scanner.next(record)) throw McapError(file, scanner.stop_reason() + kCutShort);
  if (record.opcode != static_cast<uint8_t>(Op::header)) {
    throw McapError(file, "expected a Header record" + at_offset(kMagicSize) + ", found " + op_name(record.opcode));
  }
  ByteParser header(record.content, record.length, file, record.offset, "Header");
  header_ = parse_header(header);
  data_start_ = scanner.position();

  // The end of the file: Footer, then the closing magic.
  if (size < data_start_ + kFooterAndMagicSize) {
    throw McapError(file,
                    "incomplete: no Footer and closing magic after offset " + std::to_string(data_start_) + kCutShort);
  }
  const uint64_t footer_offset = size - kFooterAndMagicSize;
  uint8_t tail[kFooterAndMagicSize];
  source_.read(footer_offset, kFooterAndMagicSize, tail, "Footer");
  if (std::memcmp(tail + kFooterAndMagicSize - kMagicSize, kMagic, kMagicSize) != 0) {
    throw McapError(file, "incomplete: no closing magic" + at_offset(size - kMagicSize) + kCutShort);
  }
  if (tail[0] != static_cast<uint8_t>(Op::footer) || load_le<uint64_t>(tail + 1) != kFooterContentSize) {
    throw McapError(file, "malformed Footer record" + at_offset(footer_offset));
  }
  ByteParser footer_in(tail + kRecordPrefixSize, kFooterContentSize, file, footer_offset, "Footer");
  const Footer footer = parse_footer(footer_in);

  if (footer.summary_start != 0) {
    read_summary(footer, footer_offset);
  }
  // No summary, or messages outside chunks (which a summary cannot index): scan the data.
  if (footer.summary_start == 0 || (chunks_.empty() && (!stats_ || stats_->message_count > 0))) {
    index_linearly(footer.summary_start != 0 ? footer.summary_start : footer_offset);
  }
  if (units_.empty()) {
    for (const ChunkInfo& chunk : chunks_) {
      units_.push_back(Unit{chunk.offset, chunk.length, true, chunk.start_ns, chunk.end_ns, &chunk});
    }
  }
}

McapReader::~McapReader() = default;

void McapReader::read_summary(const Footer& footer, uint64_t footer_offset) {
  const std::string& file = source_.path();
  if (footer.summary_start < data_start_ || footer.summary_start > footer_offset ||
      (footer.summary_offset_start != 0 &&
       (footer.summary_offset_start < footer.summary_start || footer.summary_offset_start > footer_offset))) {
    throw McapError(file, "malformed Footer record" + at_offset(footer_offset) + ": summary offsets out of range");
  }
  has_summary_ = true;
  // The summary, plus the Footer up to its CRC field, which the summary CRC also covers.
  const size_t summary_size = static_cast<size_t>(footer_offset - footer.summary_start);
  const size_t crc_covered = summary_size + kRecordPrefixSize + 16;
  ByteBuffer summary;
  summary.resize(crc_covered);
  source_.read(footer.summary_start, crc_covered, summary.data(), "summary section");
  if (footer.summary_crc != 0 && crc32(summary.data(), crc_covered) != footer.summary_crc) {
    throw McapError(file, "summary CRC mismatch (summary section" + at_offset(footer.summary_start) + " is corrupt)");
  }

  size_t walked =
      walk_records(summary.data(), summary_size, [&](uint8_t op, const uint8_t* body, uint64_t length, size_t pos) {
        const uint64_t offset = footer.summary_start + pos;
        ByteParser in(body, static_cast<size_t>(length), file, offset, op_name(op).c_str());
        switch (static_cast<Op>(op)) {
          case Op::schema:
            register_schema(parse_schema(in));
            break;
          case Op::channel:
            register_channel(parse_channel(in));
            break;
          case Op::chunk_index: {
            ChunkInfo chunk = parse_chunk_index(in);
            if (chunk.offset < data_start_ || chunk.offset > footer.summary_start ||
                chunk.length > footer.summary_start - chunk.offset) {
              throw McapError(
                  file, "malformed ChunkIndex record" + at_offset(offset) + ": chunk lies outside the data section");
            }
            chunks_.push_back(std::move(chunk));
            break;
          }
          case Op::statistics:
            stats_ = parse_statistics(in);
            break;
          case Op::metadata_index:
            metadata_indexes_.push_back(parse_metadata_index(in));
            break;
          default:
            break;  // SummaryOffset, AttachmentIndex, and records from newer writers
        }
      });
  if (walked != summary_size) {
    throw McapError(file, "malformed summary section: the record" + at_offset(footer.summary_start + walked) +
                              " runs into the Footer");
  }
  std::sort(chunks_.begin(), chunks_.end(), [](const ChunkInfo& a, const ChunkInfo& b) { return a.offset < b.offset; });
}

void McapReader::register_schema(Schema schema) {
  if (schema.id != 0) schemas_.try_emplace(schema.id, std::move(schema));
}

void McapReader::register_channel(Channel channel) { channels_.try_emplace(channel.id, std::move(channel)); }

std::vector<Metadata> McapReader::metadata() {
  std::vector<Metadata> result;
  ByteBuffer record;
  for (const MetadataIndex& index : metadata_indexes_) {
    if (index.offset > source_.size() || index.length > source_.size() - index.offset) {
      throw McapError(source_.path(), "MetadataIndex points past the end of the file" + at_offset(index.offset));
    }
    record.resize(static_cast<size_t>(index.length));
    source_.read(index.offset, record.size(), record.data(), "Metadata record");
    if (index.length < kRecordPrefixSize || record.data()[0] != static_cast<uint8_t>(Op::metadata) ||
        load_le<uint64_t>(record.data() + 1) != index.length - kRecordPrefixSize) {
      throw McapError(source_.path(),
                      "MetadataIndex points" + at_offset(index.offset) + ", where there is no Metadata record");
    }
    ByteParser in(record.data() + kRecordPrefixSize, record.size() - kRecordPrefixSize, source_.path(), index.offset,
                  "Metadata");
    result.push_back(parse_metadata(in));
  }
  return result;
}

Statistics McapReader::statistics() {
  if (!stats_) {
    Statistics counted;
    for_each_message([&](const Message& m) { note_message_stats(counted, m.channel_id, m.log_time_ns); });
    counted.schema_count = static_cast<uint32_t>(schemas_.size());
    counted.channel_count = static_cast<uint32_t>(channels_.size());
    counted.metadata_count = static_cast<uint32_t>(metadata_indexes_.size());
    counted.chunk_count = static_cast<uint32_t>(chunks_.size());
    stats_ = counted;
  }
  Statistics s = *stats_;
  s.chunks_by_compression.clear();
  s.chunk_compressed_bytes = s.chunk_uncompressed_bytes = 0;
  for (const ChunkInfo& chunk : chunks_) {
    ++s.chunks_by_compression[chunk.compression];
    s.chunk_compressed_bytes += chunk.compressed_size;
    s.chunk_uncompressed_bytes += chunk.uncompressed_size;
  }
  return s;
}

void McapReader::note_message_stats(Statistics& stats, uint16_t channel_id, uint64_t log_time_ns) {
  if (stats.message_count == 0 || log_time_ns < stats.start_ns) stats.start_ns = log_time_ns;
  if (stats.message_count == 0 || log_time_ns > stats.end_ns) stats.end_ns = log_time_ns;
  ++stats.message_count;
  ++stats.channel_message_counts[channel_id];
}

}  // namespace vpf::mcap
