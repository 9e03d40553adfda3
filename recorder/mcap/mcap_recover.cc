#include "recorder/mcap/mcap_recover.h"

#include <cstring>
#include <filesystem>
#include <vector>

#include "recorder/mcap/chunk_decoder.h"
#include "recorder/mcap/file_source.h"
#include "recorder/mcap/mcap_error.h"
#include "recorder/mcap/record_scanner.h"

namespace vpf::mcap {
namespace {

// The compression of the first chunk, from a quick walk over record prefixes.
Compression first_chunk_compression(const FileSource& source) {
  RecordScanner scanner(source, kMagicSize, source.size());
  RawRecord rec;
  while (scanner.next(rec, 256)) {
    if (rec.opcode != static_cast<uint8_t>(Op::chunk)) continue;
    if (rec.loaded < 32) break;
    uint32_t n = load_le<uint32_t>(rec.content + 28);
    if (n > rec.loaded - 32) break;
    try {
      return compression_from_name(std::string(reinterpret_cast<const char*>(rec.content + 32), n));
    } catch (const std::invalid_argument&) {
      break;
    }
  }
  return Compression::none;
}

// Copies records into the writer, keeping ids; drops what cannot be copied faithfully.
class Copier {
 public:
  Copier(McapWriter& writer, RecoverResult& result, const std::string& file)
      : writer_(writer), result_(result), file_(file), known_channels_(65536, false) {}

  // One record's content; `offset` (of the record or its chunk) only feeds messages. A
  // record that does not parse is dropped; a failure to write `fixed` propagates.
  void copy(uint8_t op, const uint8_t* body, uint64_t length, uint64_t offset) {
    ByteParser in(body, static_cast<size_t>(length), file_, offset, op_name(op).c_str());
    try {
      if (op == static_cast<uint8_t>(Op::schema)) return copy_schema(parse_schema(in));
      if (op == static_cast<uint8_t>(Op::channel)) return copy_channel(parse_channel(in), length);
      if (op == static_cast<uint8_t>(Op::metadata)) return copy_metadata(parse_metadata(in));
      if (op != static_cast<uint8_t>(Op::message)) return;
    } catch (const McapError& malformed) {
      if (malformed.file() != file_) throw;
      return drop(length);
    }
    if (length < kMessagePrefixSize - kRecordPrefixSize) return drop(length);
    Message m = parse_message(in);
    if (!known_channels_[m.channel_id]) return drop(length);
    writer_.write_message(m);
    ++result_.messages;
  }

  void drop(uint64_t content_length) { result_.bytes_dropped += kRecordPrefixSize + content_length; }

 private:
  void copy_schema(const Schema& s) {
    if (s.id == 0 || schemas_.count(s.id) != 0) return;  // invalid, or a repeat
    writer_.add_schema_with_id(s);
    schemas_.emplace(s.id, s.name);
    ++result_.schemas;
  }
  void copy_channel(const Channel& c, uint64_t length) {
    if (known_channels_[c.id]) return;  // a repeat
    if (c.schema_id != 0 && schemas_.count(c.schema_id) == 0) return drop(length);
    writer_.add_channel_with_id(c);
    known_channels_[c.id] = true;
    ++result_.channels;
  }
  void copy_metadata(const Metadata& m) {
    writer_.write_metadata(m.name, m.entries);
    ++result_.metadata;
  }

  McapWriter& writer_;
  RecoverResult& result_;
  const std::string& file_;
  std::map<uint16_t, std::string> schemas_;
  std::vector<bool> known_channels_;
};

}  // namespace

RecoverResult recover(const std::string& broken, const std::string& fixed, std::optional<Compression> compression) {
  FileSource source(broken);
  if (source.size() == 0) throw McapError(broken, "empty file (0 bytes), nothing to recover");
  uint8_t magic[kMagicSize] = {};
  size_t got = source.read_some(0, kMagicSize, magic);
  if (got < kMagicSize || std::memcmp(magic, kMagic, kMagicSize) != 0) {
    throw McapError(broken, "not an MCAP file (bad magic at offset 0)");
  }
  std::error_code ec;
  if (std::filesystem::equivalent(broken, fixed, ec)) {
    throw McapError(fixed, "is the file being recovered; write the repaired copy elsewhere");
  }

  RecoverResult result;
  RecordScanner scanner(source, kMagicSize, source.size());
  RawRecord rec;
  WriterOptions options;
  options.compression = compression.value_or(first_chunk_compression(source));
  bool have_header = scanner.next(rec) && rec.opcode == static_cast<uint8_t>(Op::header);
  if (have_header) {
    ByteParser in(rec.content, static_cast<size_t>(rec.length), broken, rec.offset, "Header");
    Header header = parse_header(in);
    options.profile = header.profile;
    options.library = header.library.empty() ? options.library : header.library;
  } else if (scanner.stop_reason().empty()) {
    throw McapError(broken, "not an MCAP file (no Header record" + at_offset(kMagicSize) + ")");
  }

  McapWriter writer(fixed, options);
  Copier copier(writer, result, broken);
  ChunkDecoder decoder;
  ByteBuffer decompressed;
  bool data_end = !have_header;
  while (!data_end && scanner.next(rec)) {
    switch (static_cast<Op>(rec.opcode)) {
      case Op::chunk: {
        DecodedChunk chunk;
        try {
          chunk = decoder.decode(broken, rec.offset, rec.content, rec.length, decompressed);
        } catch (const McapError&) {  // complete but corrupt: skip it, keep going
          ++result.corrupt_chunks;
          copier.drop(rec.length);
          break;
        }
        ++result.chunks;
        size_t walked =
            walk_records(chunk.records, chunk.size, [&](uint8_t op, const uint8_t* body, uint64_t length, size_t) {
              copier.copy(op, body, length, rec.offset);
            });
        result.bytes_dropped += chunk.size - walked;
        break;
      }
      case Op::schema:
      case Op::channel:
      case Op::message:
      case Op::metadata:
        copier.copy(rec.opcode, rec.content, rec.length, rec.offset);
        break;
      case Op::data_end:
      case Op::footer:
        result.stopped_because = "end of the data section" + at_offset(rec.offset) + ": the file was complete";
        data_end = true;
        break;
      case Op::header:
        result.stopped_because = "a second Header record" + at_offset(rec.offset);
        data_end = true;
        break;
      case Op::message_index:
      case Op::chunk_index:
      case Op::statistics:
      case Op::metadata_index:
      case Op::summary_offset:
      case Op::attachment_index:
        break;  // indexes: the writer builds fresh ones
      default:
        copier.drop(rec.length);
        break;  // attachments, records we do not know
    }
  }
  if (!data_end) {
    result.stopped_because = scanner.stop_reason().empty() ? "end of file" : scanner.stop_reason();
    result.bytes_dropped += source.size() - scanner.position();
  } else if (!have_header) {
    result.stopped_because = scanner.stop_reason();
    result.bytes_dropped += source.size() - kMagicSize;
  }
  writer.close();
  return result;
}

}  // namespace vpf::mcap
