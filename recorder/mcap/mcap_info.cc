#include "recorder/mcap/mcap_info.h"

#include "recorder/mcap/mcap_reader.h"

namespace vpf::mcap {

McapInfo info(const std::string& file) {
  McapReader reader(file);
  const Statistics stats = reader.statistics();
  McapInfo out;
  out.file = file;
  out.file_size_bytes = reader.file_size_bytes();
  out.profile = reader.profile();
  out.library = reader.library();
  out.indexed = reader.has_summary();
  out.message_count = stats.message_count;
  out.start_ns = stats.start_ns;
  out.end_ns = stats.end_ns;
  out.duration_ns = stats.end_ns - stats.start_ns;
  out.chunk_count = static_cast<uint32_t>(reader.chunks().size());
  out.chunks_by_compression = stats.chunks_by_compression;
  out.chunk_compressed_bytes = stats.chunk_compressed_bytes;
  out.chunk_uncompressed_bytes = stats.chunk_uncompressed_bytes;
  out.attachment_count = stats.attachment_count;
  for (const auto& [id, channel] : reader.channels()) {
    TopicInfo topic;
    topic.channel_id = id;
    topic.topic = channel.topic;
    topic.message_encoding = channel.message_encoding;
    auto schema = reader.schemas().find(channel.schema_id);
    if (schema != reader.schemas().end()) {
      topic.schema_name = schema->second.name;
      topic.schema_encoding = schema->second.encoding;
    }
    auto count = stats.channel_message_counts.find(id);
    topic.message_count = count != stats.channel_message_counts.end() ? count->second : 0;
    out.topics.push_back(std::move(topic));
  }
  out.metadata = reader.metadata();
  return out;
}

}  // namespace vpf::mcap
