#include "recorder/record_session.h"

#include <cstdio>
#include <memory>
#include <set>
#include <thread>

#include "foxglove/observation_views.h"
#include "pipeline/clock.h"
#include "pipeline/reader.h"
#include "pipeline/stop.h"
#include "pipeline/writer.h"
#include "recorder/control.h"
#include "recorder/observation_decoder.h"
#include "recorder/raw_topic_reader.h"

namespace vpf::recorder {
namespace {

// The Foxglove view of each recorded observation (foxglove/observation_views.h): its own
// channels, declared at an environment's first observation in each file.
class FoxgloveChannels {
 public:
  void write(mcap::McapWriter& writer, const RecordedMessage& m) {
    const msg::Observation* observation = decoder_.decode(m.cdr.data(), m.cdr.size());
    if (!observation) return;  // not an Observation: the raw channel keeps it as it came
    const auto [camera, tf] = channels_of(writer, observation->key().env_id());
    const auto stamp_ns = static_cast<int64_t>(m.publish_time_ns);
    const auto sequence = static_cast<uint32_t>(m.sequence);
    const std::vector<uint8_t> image = foxglove::camera_image_cdr(*observation, stamp_ns);
    writer.write_message(camera, sequence, m.log_time_ns, m.publish_time_ns, image.data(), image.size());
    const std::vector<uint8_t> pose = foxglove::tcp_transform_cdr(*observation, stamp_ns);
    writer.write_message(tf, sequence, m.log_time_ns, m.publish_time_ns, pose.data(), pose.size());
    const std::vector<uint8_t> mount = foxglove::camera_mount_cdr(observation->key().env_id(), stamp_ns);
    writer.write_message(tf, sequence, m.log_time_ns, m.publish_time_ns, mount.data(), mount.size());
  }

 private:
  std::pair<uint16_t, uint16_t> channels_of(mcap::McapWriter& writer, uint32_t env_id) {
    auto found = channels_.find(env_id);
    if (found != channels_.end()) return found->second;
    const std::string& idl = foxglove::schema_text();
    const uint16_t image_schema = writer.add_schema(foxglove::kRawImageSchema, foxglove::kSchemaEncoding, idl);
    const uint16_t tf_schema = writer.add_schema(foxglove::kFrameTransformSchema, foxglove::kSchemaEncoding, idl);
    const std::pair<uint16_t, uint16_t> ids{
        writer.add_channel(image_schema, foxglove::camera_topic(env_id), foxglove::kMessageEncoding),
        writer.add_channel(tf_schema, foxglove::transform_topic(env_id), foxglove::kMessageEncoding)};
    return channels_.emplace(env_id, ids).first->second;
  }

  ObservationDecoder decoder_;
  std::map<uint32_t, std::pair<uint16_t, uint16_t>> channels_;  // env id -> (camera, tf)
};

// One MCAP file of a (possibly split) recording, with every channel declared up front
// so a file lists its topics even before their first message.
class RecordingFile {
 public:
  RecordingFile(const std::string& file, const RecordOptions& options) : file_(file) {
    mcap::WriterOptions writer_options;
    writer_options.compression = options.compression;
    writer_ = std::make_unique<mcap::McapWriter>(file, writer_options);
    writer_->write_metadata("vpf", options.metadata);
    for (const TopicInfo* topic : options.topics) {
      const uint16_t schema = writer_->add_schema(topic->type_name, "omgidl", idl_schema_text());
      channels_.push_back(writer_->add_channel(schema, topic->topic, "cdr", {{"dds_type", topic->type_name}}));
      is_observation_.push_back(options.foxglove && topic->topic == kObservationTopic);
    }
    start_ns_ = steady_clock_ns();
  }

  void write(const RecordedMessage& m) {
    writer_->write_message(channels_[m.topic_index], static_cast<uint32_t>(m.sequence), m.log_time_ns,
                           m.publish_time_ns, m.cdr.data(), m.cdr.size());
    if (is_observation_[m.topic_index]) foxglove_.write(*writer_, m);
  }
  void flush() { writer_->flush(); }
  void close(const std::map<std::string, std::string>& episodes) {
    if (!episodes.empty()) writer_->write_metadata("episodes", episodes);
    writer_->close();
  }
  uint64_t bytes() const { return writer_->bytes_written(); }
  double age_s() const { return (steady_clock_ns() - start_ns_) * 1e-9; }
  const std::string& name() const { return file_; }

 private:
  static constexpr const char* kObservationTopic = "vpf/observation";
  std::string file_;
  std::unique_ptr<mcap::McapWriter> writer_;
  std::vector<uint16_t> channels_;
  std::vector<bool> is_observation_;  // by topic index: gets Foxglove channels too
  FoxgloveChannels foxglove_;
  int64_t start_ns_ = 0;
};

// Path, direction and seed of every episode begun, for the recording's metadata.
void note_episode(const RecordedMessage& m, const RecordOptions& options, std::map<std::string, std::string>& out) {
  if (options.topics[m.topic_index]->topic != "vpf/episode") return;
  const auto episode = decode_episode(m.cdr);
  if (!episode || episode->event() != msg::EPISODE_BEGIN) return;
  out["env " + std::to_string(episode->env_id()) + " episode " + std::to_string(episode->episode())] =
      "path=" + episode->path_name() + " direction=" + (episode->direction() < 0 ? "-x" : "+x") +
      " seed=" + std::to_string(episode->seed());
}

}  // namespace

std::string split_file_name(const std::string& output_file, size_t index) {
  const auto dot = output_file.rfind(".mcap");
  const std::string stem = dot == std::string::npos ? output_file : output_file.substr(0, dot);
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "_%03zu.mcap", index);
  return stem + suffix;
}

constexpr size_t kSmallBatch = 64;

RecordSummary record(const RecordOptions& options, Participant& participant) {
  const bool splitting = options.split_size_bytes > 0 || options.split_duration_s > 0;
  MessageQueue queue(4096);
  RecordSummary summary;
  std::vector<uint64_t> per_topic(options.topics.size(), 0);
  std::map<std::string, std::string> episodes;

  size_t file_index = 0;
  auto open_next = [&] {
    const std::string name = splitting ? split_file_name(options.output_file, file_index++) : options.output_file;
    summary.files.push_back(name);
    return std::make_unique<RecordingFile>(name, options);
  };
  std::unique_ptr<RecordingFile> file = open_next();

  std::vector<std::unique_ptr<RawTopicReader>> readers;
  for (size_t i = 0; i < options.topics.size(); ++i)
    readers.push_back(std::make_unique<RawTopicReader>(participant, *options.topics[i], i, queue));
  // On any exit (an exception from a full disk included) the queue is closed before the
  // readers are joined, so a reader blocked on a full queue can finish.
  struct QueueCloser {
    MessageQueue& queue;
    ~QueueCloser() { queue.close(); }
  } closer{queue};
  ControlChannel control(participant.options(), "record", options.output_file);

  const int64_t start_ns = steady_clock_ns();
  int64_t last_flush_ns = start_ns;
  std::deque<RecordedMessage> batch;
  bool stopping = false;
  auto all_readers_finished = [&] {
    for (auto& reader : readers)
      if (!reader->finished()) return false;
    return true;
  };
  for (;;) {
    if (!stopping && (stop_requested() || control.stop_requested() ||
                      (options.duration_s > 0 && (steady_clock_ns() - start_ns) * 1e-9 >= options.duration_s))) {
      stopping = true;
      for (auto& reader : readers) reader->request_stop();  // they drain what already arrived
    }
    // Checked before popping: whatever a finished reader queued is in this last batch.
    const bool last_round = stopping && all_readers_finished();
    queue.pop_all(batch, std::chrono::milliseconds(20));
    const bool paused = control.paused();
    for (auto& m : batch) {
      if (paused) continue;  // taken from DDS (so publishers never block) but not kept
      file->write(m);
      ++summary.messages;
      ++per_topic[m.topic_index];
      note_episode(m, options, episodes);
    }
    // A short batch means the writer thread woke for a few messages: let the next batch
    // gather for 1 ms (a recorder's latency does not matter; each wake-up costs here).
    if (batch.size() < kSmallBatch && !batch.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    batch.clear();
    const int64_t now_ns = steady_clock_ns();
    if ((now_ns - last_flush_ns) * 1e-9 >= options.flush_interval_s) {
      file->flush();
      last_flush_ns = now_ns;
    }
    if (splitting && !stopping &&
        ((options.split_size_bytes && file->bytes() >= options.split_size_bytes) ||
         (options.split_duration_s > 0 && file->age_s() >= options.split_duration_s))) {
      summary.bytes += file->bytes();
      file->close(episodes);
      file = open_next();
    }
    control.publish_status(paused ? "paused" : "running", summary.messages, summary.bytes + file->bytes(),
                           (now_ns - start_ns) * 1e-9, 0.0);
    if (last_round) break;
  }
  for (auto& reader : readers) reader->stop();
  queue.close();
  summary.bytes += file->bytes();
  file->close(episodes);
  control.publish_status("finished", summary.messages, summary.bytes, (steady_clock_ns() - start_ns) * 1e-9, 0.0, true);
  for (size_t i = 0; i < options.topics.size(); ++i)
    summary.messages_per_topic[options.topics[i]->topic] = per_topic[i];
  return summary;
}

}  // namespace vpf::recorder
