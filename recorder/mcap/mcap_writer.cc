#include "recorder/mcap/mcap_writer.h"

#include "recorder/mcap/crc32.h"
#include "recorder/mcap/mcap_error.h"

namespace vpf::mcap {

McapWriter::McapWriter(const std::string& file, const WriterOptions& options)
    : options_(options),
      sink_(file),
      compressor_(options.compression, options.compression_level),
      chunk_(options.chunk_size_bytes) {
  if (options.chunk_size_bytes == 0) throw McapError(file, "chunk_size_bytes must be > 0");
  sink_.write(kMagic, kMagicSize);
  encode_header(scratch_, Header{options.profile, options.library});
  write_record_buffer();
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (...) {
    // close() reports errors to whoever calls it; a destructor must not throw.
  }
}

void McapWriter::check_writable() const {
  if (closed_) throw McapError(sink_.path(), "write after close");
  if (sink_.failed()) throw McapError(sink_.path(), sink_.error() + " (an earlier write failed)");
}

void McapWriter::write_record_buffer() {
  struct ClearAfter {
    ByteBuffer& buffer;
    ~ClearAfter() { buffer.clear(); }
  } clear_after{scratch_};  // also when the write throws: the next record starts clean
  sink_.write(scratch_.data(), scratch_.size());
}

uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding, std::string_view data) {
  for (const auto& [id, s] : schemas_) {
    if (s.name == name && s.encoding == encoding && s.data == data) return id;
  }
  uint16_t id = schemas_.empty() ? 1 : schemas_.rbegin()->first + 1;
  if (id == 0) throw McapError(sink_.path(), "too many schemas (65535)");
  add_schema_with_id(Schema{id, name, encoding, std::string(data)});
  return id;
}

void McapWriter::add_schema_with_id(const Schema& schema) {
  check_writable();
  if (schema.id == 0) throw McapError(sink_.path(), "schema id 0 is reserved");
  auto it = schemas_.find(schema.id);
  if (it != schemas_.end()) {
    const Schema& s = it->second;
    if (s.name == schema.name && s.encoding == schema.encoding && s.data == schema.data) return;
    throw McapError(sink_.path(), "schema id " + std::to_string(schema.id) + " already in use");
  }
  encode_schema(scratch_, schema);
  write_record_buffer();
  schemas_.emplace(schema.id, schema);
}

uint16_t McapWriter::add_channel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                                 const std::map<std::string, std::string>& metadata) {
  for (const auto& [id, c] : channels_) {
    if (c.schema_id == schema_id && c.topic == topic && c.message_encoding == message_encoding &&
        c.metadata == metadata) {
      return id;
    }
  }
  uint16_t id = channels_.empty() ? 1 : channels_.rbegin()->first + 1;
  if (id == 0) throw McapError(sink_.path(), "too many channels (65535)");
  add_channel_with_id(Channel{id, schema_id, topic, message_encoding, metadata});
  return id;
}

void McapWriter::add_channel_with_id(const Channel& channel) {
  check_writable();
  if (channel.schema_id != 0 && schemas_.count(channel.schema_id) == 0) {
    throw McapError(sink_.path(),
                    "channel '" + channel.topic + "' refers to unknown schema id " + std::to_string(channel.schema_id));
  }
  auto it = channels_.find(channel.id);
  if (it != channels_.end()) {
    const Channel& c = it->second;
    if (c.schema_id == channel.schema_id && c.topic == channel.topic &&
        c.message_encoding == channel.message_encoding && c.metadata == channel.metadata) {
      return;
    }
    throw McapError(sink_.path(), "channel id " + std::to_string(channel.id) + " already in use");
  }
  // Written at once, outside any chunk: it precedes every chunk holding its messages, so a
  // file cut short still names the channel of every complete chunk.
  encode_channel(scratch_, channel);
  write_record_buffer();
  channels_.emplace(channel.id, channel);
  if (channel.id >= counts_.size()) counts_.resize(size_t{channel.id} + 1, 0);
}

void McapWriter::write_message(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns, uint64_t publish_time_ns,
                               const uint8_t* data, size_t size) {
  check_writable();
  if (channel_id >= counts_.size() || channels_.count(channel_id) == 0) {
    throw McapError(sink_.path(), "write_message: unknown channel id " + std::to_string(channel_id));
  }
  chunk_.add_message(channel_id, sequence, log_time_ns, publish_time_ns, data, size);
  if (stats_.message_count == 0 || log_time_ns < stats_.start_ns) stats_.start_ns = log_time_ns;
  if (stats_.message_count == 0 || log_time_ns > stats_.end_ns) stats_.end_ns = log_time_ns;
  ++stats_.message_count;
  ++counts_[channel_id];
  if (chunk_.size_bytes() >= options_.chunk_size_bytes) write_chunk();
}

void McapWriter::write_chunk() {
  if (chunk_.empty()) return;
  const ByteBuffer& records = chunk_.records();
  uint32_t records_crc = chunk_.crc();
  const std::string_view compression = compression_name(options_.compression);
  const bool compressed = options_.compression != Compression::none;
  if (compressed) {
    try {
      compressor_.compress(records.data(), records.size(), compressed_);
    } catch (const std::runtime_error& e) {
      throw McapError(sink_.path(), std::string("compressing a chunk failed: ") + e.what());
    }
  }
  const ByteBuffer& body = compressed ? compressed_ : records;

  ChunkInfo info;
  info.start_ns = chunk_.start_ns();
  info.end_ns = chunk_.end_ns();
  info.offset = sink_.position();
  info.compression = std::string(compression);
  info.compressed_size = body.size();
  info.uncompressed_size = records.size();

  // The Chunk record: its fixed fields, then the records written straight from their buffer.
  size_t length_at = begin_record(scratch_, Op::chunk);
  scratch_.put_u64(info.start_ns);
  scratch_.put_u64(info.end_ns);
  scratch_.put_u64(info.uncompressed_size);
  scratch_.put_u32(records_crc);
  scratch_.put_string(compression);
  scratch_.put_u64(body.size());
  scratch_.patch_u64(length_at, scratch_.size() - length_at - 8 + body.size());
  info.length = scratch_.size() + body.size();
  write_record_buffer();
  if (compressed) {
    sink_.write(body.data(), body.size());
  } else {
    sink_.write_known_crc(body.data(), body.size(), records_crc);  // no second CRC pass
  }

  // One MessageIndex per channel, right after the chunk.
  uint64_t index_start = sink_.position();
  for (uint16_t channel_id : chunk_.channels()) {
    info.message_index_offsets[channel_id] = index_start + scratch_.size();
    encode_message_index(scratch_, channel_id, chunk_.index(channel_id));
  }
  info.message_index_length = scratch_.size();
  write_record_buffer();

  chunk_indexes_.push_back(std::move(info));
  chunk_.clear();
}

void McapWriter::write_metadata(const std::string& name, const std::map<std::string, std::string>& entries) {
  check_writable();
  MetadataIndex index{sink_.position(), 0, name};
  encode_metadata(scratch_, Metadata{name, entries});
  index.length = scratch_.size();
  write_record_buffer();
  metadata_indexes_.push_back(std::move(index));
}

void McapWriter::flush() {
  check_writable();
  write_chunk();
  sink_.flush();
}

void McapWriter::close() {
  if (closed_) return;
  closed_ = true;
  if (sink_.failed()) {
    sink_.abandon();
    return;
  }
  try {
    write_chunk();
    write_summary();
    sink_.close();
  } catch (...) {
    sink_.abandon();
    throw;
  }
}

}  // namespace vpf::mcap
