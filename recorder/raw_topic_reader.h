#pragma once
// Reads one topic as raw CDR bytes and queues every sample with its identity. The QoS
// is the topic's own reader profile (reliable for training streams), so the recorder
// receives everything a trainer would. Samples are queued from Fast DDS's receive
// thread (a CallbackReader): no hand-off to a thread of ours, so the recorder keeps
// up with the fastest lossless stream. A full queue holds the receive thread, and
// reliable writers then wait: a slow disk slows the publishers instead of losing data.
// vpf/observation is also read from vpf/observation_batch, cut into single observations
// (recorder/observation_batch_cdr.h): a recording holds them one by one either way.

#include <atomic>
#include <memory>
#include <mutex>
#include <string>

#include "pipeline/reader.h"
#include "recorder/raw_type.h"
#include "recorder/recorded_message.h"
#include "recorder/topic_catalog.h"

namespace vpf::recorder {

class RawTopicReader {
 public:
  RawTopicReader(Participant& participant, const TopicInfo& topic, size_t topic_index, MessageQueue& queue);

  // After this, nothing more is queued; returns at once.
  void request_stop() { stopping_.store(true); }
  // Stopping, and no sample is being queued: everything this reader queued is in the queue.
  bool finished() const { return stopping_.load() && queuing_.load() == 0; }
  void stop() { request_stop(); }
  uint64_t received() const { return received_.load(); }

 private:
  void queue_sample(RawSample& sample, const SampleIdentity& id);
  void queue_batch(RawSample& batch, const SampleIdentity& id);
  void queue_message(uint64_t sequence, int64_t source_stamp_ns, std::vector<uint8_t>&& cdr);

  size_t topic_index_;
  MessageQueue& queue_;
  std::atomic<bool> stopping_{false};
  std::atomic<int> queuing_{0};  // callbacks between their stop check and their push
  std::atomic<uint64_t> received_{0};
  std::mutex log_time_mutex_;  // the two readers may call back from two threads
  uint64_t last_log_time_ns_ = 0;
  uint64_t bad_batches_ = 0;
  std::string topic_name_;
  // Last: their callbacks end before the members above go. The batch reader (a topic with
  // a batch topic, TopicInfo::batch) stores each of a batch's samples as one message.
  CallbackReader<RawSample> reader_;
  std::unique_ptr<CallbackReader<RawSample>> batch_reader_;
};

eprosima::fastdds::dds::Topic* raw_topic(Participant& participant, const TopicInfo& topic);

}  // namespace vpf::recorder
