#include "recorder/raw_topic_reader.h"

#include <algorithm>

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "pipeline/clock.h"
#include "pipeline/stop.h"
#include "recorder/raw_type.h"

namespace vpf::recorder {

eprosima::fastdds::dds::Topic* raw_topic(Participant& participant, const TopicInfo& topic) {
  return participant.topic(topic.topic, eprosima::fastdds::dds::TypeSupport(
                                            new RawPubSubType(topic.type_name, topic.max_serialized_bytes)));
}

RawTopicReader::RawTopicReader(Participant& participant, const TopicInfo& topic, size_t topic_index,
                               MessageQueue& queue)
    : core_(participant, raw_topic(participant, topic), topic.reader_profile),
      topic_index_(topic_index),
      queue_(queue),
      thread_([this] {
        // Latency does not matter to a recorder; fewer wake-ups raise its throughput.
        core_.set_batch_wait(std::chrono::microseconds(200));
        run();
      }) {}

RawTopicReader::~RawTopicReader() { stop(); }

void RawTopicReader::stop() {
  stopping_ = true;
  if (thread_.joinable()) thread_.join();
}

void RawTopicReader::run() {
  RawSample sample;
  eprosima::fastdds::dds::SampleInfo info;
  auto take_all = [&] {
    bool took = false;
    while (core_.raw()->take_next_sample(&sample, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      took = true;
      if (!info.valid_data) continue;
      const SampleIdentity id = identity_of(info);
      RecordedMessage message;
      message.topic_index = topic_index_;
      message.sequence = id.sequence_number;
      // Log time = when the recorder took it, never before the previous one: DDS's own
      // reception stamp is earlier for a sample that overtook a retransmitted one, and
      // readers sort by log time, which would undo the writer's order.
      last_log_time_ns_ = std::max<uint64_t>(last_log_time_ns_ + 1, static_cast<uint64_t>(wall_clock_ns()));
      message.log_time_ns = last_log_time_ns_;
      message.publish_time_ns = static_cast<uint64_t>(id.source_stamp_ns);
      message.cdr = std::move(sample.cdr);
      queue_.push(std::move(message));
      ++received_;
    }
    return took;
  };
  while (!stopping_) {
    if (take_all()) continue;
    // After SIGINT wait_for_data returns at once; the owner stops us after draining.
    if (!core_.wait_for_data(std::chrono::milliseconds(50)) && stop_requested())
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  take_all();  // what arrived while stopping
  finished_ = true;
}
}  // namespace vpf::recorder
