#include "foxglove/bridge.h"

#include <deque>
#include <map>
#include <memory>

#include "foxglove/observation_views.h"
#include "pipeline/clock.h"
#include "pipeline/log.h"
#include "pipeline/stop.h"
#include "recorder/observation_decoder.h"
#include "recorder/raw_topic_reader.h"

namespace vpf::foxglove {
namespace {

constexpr const char* kObservationTopic = "vpf/observation";

// The camera and transform channels of each environment, advertised at its first observation.
class ObservationViews {
 public:
  explicit ObservationViews(FoxgloveServer& server) : server_(server) {}

  void publish(const recorder::RecordedMessage& m) {
    const msg::Observation* observation = decoder_.decode(m.cdr.data(), m.cdr.size());
    if (!observation) return;
    const uint32_t env_id = observation->key().env_id();
    const auto [camera, tf] = channels_of(env_id);
    const auto stamp_ns = static_cast<int64_t>(m.publish_time_ns);
    if (server_.has_subscribers(camera)) send(camera, m, camera_image_cdr(*observation, stamp_ns));
    if (server_.has_subscribers(tf)) {
      send(tf, m, tcp_transform_cdr(*observation, stamp_ns));
      send(tf, m, camera_mount_cdr(env_id, stamp_ns));
    }
  }

 private:
  void send(uint32_t channel, const recorder::RecordedMessage& m, const std::vector<uint8_t>& cdr) {
    server_.publish(channel, m.log_time_ns, cdr.data(), cdr.size());
  }

  std::pair<uint32_t, uint32_t> channels_of(uint32_t env_id) {
    const auto found = channels_.find(env_id);
    if (found != channels_.end()) return found->second;
    const std::pair<uint32_t, uint32_t> ids{
        server_.add_channel(
            {0, camera_topic(env_id), kMessageEncoding, kRawImageSchema, schema_text(), kSchemaEncoding}),
        server_.add_channel(
            {0, transform_topic(env_id), kMessageEncoding, kFrameTransformSchema, schema_text(), kSchemaEncoding})};
    return channels_.emplace(env_id, ids).first->second;
  }

  FoxgloveServer& server_;
  recorder::ObservationDecoder decoder_;
  std::map<uint32_t, std::pair<uint32_t, uint32_t>> channels_;  // env id -> (camera, tf)
};

void log_status(const FoxgloveServer& server, uint64_t received) {
  const ServerStats s = server.stats();
  log_info(std::to_string(s.clients_now) + " client(s) connected, " + std::to_string(received) + " DDS samples in, " +
           std::to_string(s.messages_sent) + " messages sent, " + std::to_string(s.messages_dropped) + " dropped");
}

}  // namespace

BridgeSummary run_bridge(const BridgeOptions& options, Participant& participant,
                         const std::function<void(uint16_t port)>& on_listening) {
  FoxgloveServer server(options.server);
  std::vector<uint32_t> raw_channel;  // by topic index
  for (const recorder::TopicInfo* topic : options.topics)
    raw_channel.push_back(server.add_channel(
        {0, topic->topic, kMessageEncoding, topic->type_name, recorder::idl_schema_text(), kSchemaEncoding}));
  ObservationViews views(server);

  // Sized for bursts; the loop below only hands bytes to the server, which never blocks.
  recorder::MessageQueue queue(4096);
  std::vector<std::unique_ptr<recorder::RawTopicReader>> readers;
  for (size_t i = 0; i < options.topics.size(); ++i)
    readers.push_back(std::make_unique<recorder::RawTopicReader>(participant, *options.topics[i], i, queue));
  struct QueueCloser {
    recorder::MessageQueue& queue;
    ~QueueCloser() { queue.close(); }
  } closer{queue};
  on_listening(server.port());

  BridgeSummary summary;
  const int64_t start_ns = steady_clock_ns();
  int64_t last_status_ns = start_ns;
  std::deque<recorder::RecordedMessage> batch;
  while (!stop_requested() &&
         !(options.duration_s > 0 && (steady_clock_ns() - start_ns) * 1e-9 >= options.duration_s)) {
    queue.pop_all(batch, std::chrono::milliseconds(20));
    for (const recorder::RecordedMessage& m : batch) {
      ++summary.samples_received;
      const uint32_t channel = raw_channel[m.topic_index];
      if (server.has_subscribers(channel)) server.publish(channel, m.log_time_ns, m.cdr.data(), m.cdr.size());
      if (options.foxglove_views && options.topics[m.topic_index]->topic == kObservationTopic) views.publish(m);
    }
    batch.clear();
    const int64_t now_ns = steady_clock_ns();
    if (options.status_interval_s > 0 && (now_ns - last_status_ns) * 1e-9 >= options.status_interval_s) {
      log_status(server, summary.samples_received);
      last_status_ns = now_ns;
    }
  }
  for (auto& reader : readers) reader->stop();
  queue.close();
  readers.clear();
  summary.server = server.stats();
  return summary;
}

}  // namespace vpf::foxglove
