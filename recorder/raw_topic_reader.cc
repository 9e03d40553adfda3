#include "recorder/raw_topic_reader.h"

#include <algorithm>
#include <cstdio>

#include "recorder/observation_batch_cdr.h"

#include "pipeline/clock.h"

namespace vpf::recorder {

eprosima::fastdds::dds::Topic* raw_topic(Participant& participant, const TopicInfo& topic) {
  return participant.topic(
      topic.topic, eprosima::fastdds::dds::TypeSupport(new RawPubSubType(topic.type_name, topic.max_serialized_bytes)));
}

RawTopicReader::RawTopicReader(Participant& participant, const TopicInfo& topic, size_t topic_index,
                               MessageQueue& queue)
    : topic_index_(topic_index),
      queue_(queue),
      topic_name_(topic.topic),
      reader_(
          participant, raw_topic(participant, topic),
          [this](RawSample& data, const SampleIdentity& id) { queue_sample(data, id); }, topic.reader_profile) {
  if (!topic.batch) return;
  const TopicInfo::BatchSource& batch = *topic.batch;
  eprosima::fastdds::dds::Topic* batch_topic = participant.topic(
      batch.topic, eprosima::fastdds::dds::TypeSupport(new RawPubSubType(batch.type_name, batch.max_serialized_bytes)));
  batch_reader_ = std::make_unique<CallbackReader<RawSample>>(
      participant, batch_topic, [this](RawSample& data, const SampleIdentity& id) { queue_batch(data, id); },
      batch.reader_profile);
}

// Announce, then check: finished() reads the two in the other order, so either it sees a
// callback queuing or that callback sees the stop (both atomics are seq_cst).
void RawTopicReader::queue_sample(RawSample& sample, const SampleIdentity& id) {
  queuing_.fetch_add(1);
  if (!stopping_.load()) queue_message(id.sequence_number, id.source_stamp_ns, std::move(sample.cdr));
  queuing_.fetch_sub(1);
}

// Each observation of a batch becomes the message its own sample would have been,
// numbered as the batch's writer counted it (first_sequence + i).
void RawTopicReader::queue_batch(RawSample& batch, const SampleIdentity& id) {
  queuing_.fetch_add(1);
  std::string error;
  const std::optional<ObservationBatchView> view = view_observation_batch(batch.cdr, error);
  if (!view) {
    if (bad_batches_++ == 0)
      std::fprintf(stderr, "vpf record: %s: skipping a malformed batch (writer sequence %llu): %s\n",
                   topic_name_.c_str(), static_cast<unsigned long long>(id.sequence_number), error.c_str());
  } else if (!stopping_.load()) {
    for (uint32_t i = 0; i < view->count; ++i)
      queue_message(view->first_sequence + i, id.source_stamp_ns, view->observation_cdr(i));
  }
  queuing_.fetch_sub(1);
}

void RawTopicReader::queue_message(uint64_t sequence, int64_t source_stamp_ns, std::vector<uint8_t>&& cdr) {
  RecordedMessage message;
  message.topic_index = topic_index_;
  message.sequence = sequence;
  {
    // Log time = when the recorder took it, never before the previous one: DDS's own
    // reception stamp is earlier for a sample that overtook a retransmitted one, and
    // readers sort by log time, which would undo the writer's order.
    std::lock_guard lock(log_time_mutex_);
    last_log_time_ns_ = std::max<uint64_t>(last_log_time_ns_ + 1, static_cast<uint64_t>(wall_clock_ns()));
    message.log_time_ns = last_log_time_ns_;
  }
  message.publish_time_ns = static_cast<uint64_t>(source_stamp_ns);
  message.cdr = std::move(cdr);
  queue_.push(std::move(message));
  received_.fetch_add(1);
}

}  // namespace vpf::recorder
