#pragma once
// Typed DDS writer for one vpf topic, QoS from the topic's traffic-class profile.
// write() never drops a sample: under KEEP_ALL a full history makes Fast DDS 2.9
// return false (often well before max_blocking_time), so it retries until the
// reader catches up, a stop is requested, or kWriteGiveUp passes.

#include <chrono>
#include <string>
#include <string_view>

#include <fastdds/dds/publisher/DataWriter.hpp>

#include "pipeline/participant.h"

namespace vpf {

// Type-independent part, compiled once in writer.cc.
class WriterCore {
 public:
  WriterCore(Participant& participant, eprosima::fastdds::dds::Topic* topic, std::string_view profile);
  ~WriterCore();
  WriterCore(const WriterCore&) = delete;
  WriterCore& operator=(const WriterCore&) = delete;

  bool write(void* sample);
  size_t matched_readers() const;
  // Waits until at least `count` readers matched. False on timeout or stop.
  bool wait_for_readers(size_t count, std::chrono::milliseconds timeout) const;
  // Waits until every matched reliable reader acknowledged every sample.
  bool wait_acknowledged(std::chrono::milliseconds timeout) const;
  const std::string& topic_name() const { return topic_name_; }
  // How often write() found the history full and had to wait: back-pressure from readers.
  uint64_t blocked_writes() const { return blocked_writes_; }

 private:
  Participant& participant_;
  uint64_t blocked_writes_ = 0;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::string topic_name_;
};

constexpr std::chrono::seconds kWriteGiveUp{30};

template <class T>
class Writer {
 public:
  explicit Writer(Participant& participant, std::string_view profile = writer_profile(TopicTraits<T>::traffic))
      : core_(participant, participant.topic<T>(), profile) {}

  // True when written; false only when a stop was requested while blocked.
  bool write(const T& sample) { return core_.write(const_cast<T*>(&sample)); }
  size_t matched_readers() const { return core_.matched_readers(); }
  bool wait_for_readers(size_t count, std::chrono::milliseconds timeout) const {
    return core_.wait_for_readers(count, timeout);
  }
  bool wait_acknowledged(std::chrono::milliseconds timeout) const { return core_.wait_acknowledged(timeout); }
  uint64_t blocked_writes() const { return core_.blocked_writes(); }

 private:
  WriterCore core_;
};

}  // namespace vpf
