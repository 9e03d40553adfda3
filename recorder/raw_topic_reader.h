#pragma once
// Reads one topic as raw CDR bytes on its own thread and queues every sample with
// its identity. The QoS is the topic's own reader profile (reliable for training
// streams), so the recorder receives everything a trainer would.

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "pipeline/reader.h"
#include "recorder/recorded_message.h"
#include "recorder/topic_catalog.h"

namespace vpf::recorder {

class RawTopicReader {
 public:
  RawTopicReader(Participant& participant, const TopicInfo& topic, size_t topic_index, MessageQueue& queue);
  ~RawTopicReader();  // stops and joins

  void request_stop() { stopping_ = true; }  // returns at once; the thread drains and ends
  bool finished() const { return finished_; }
  void stop();                                // request_stop() + join
  uint64_t received() const { return received_; }

 private:
  void run();

  ReaderCore core_;
  size_t topic_index_;
  MessageQueue& queue_;
  std::atomic<bool> stopping_{false};
  std::atomic<bool> finished_{false};
  std::atomic<uint64_t> received_{0};
  uint64_t last_log_time_ns_ = 0;
  std::thread thread_;
};

eprosima::fastdds::dds::Topic* raw_topic(Participant& participant, const TopicInfo& topic);

}  // namespace vpf::recorder
