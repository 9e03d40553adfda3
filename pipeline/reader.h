#pragma once
// Typed DDS reader for one vpf topic: a wait-set take loop that keeps each
// sample's identity (writer GUID, sequence number, source timestamp).
// Waits in slices of kStopPollInterval so SIGINT/SIGTERM end it cleanly.

#include <chrono>
#include <string>
#include <string_view>
#include <vector>

#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastrtps/types/TypesBase.h>

#include "pipeline/participant.h"
#include "pipeline/sample_identity.h"

namespace vpf {

class ReaderCore {
 public:
  ReaderCore(Participant& participant, eprosima::fastdds::dds::Topic* topic, std::string_view profile);
  ~ReaderCore();
  ReaderCore(const ReaderCore&) = delete;
  ReaderCore& operator=(const ReaderCore&) = delete;

  // True when data may be available; false on timeout or stop.
  bool wait_for_data(std::chrono::nanoseconds timeout);
  size_t matched_writers() const;
  bool wait_for_writers(size_t count, std::chrono::milliseconds timeout) const;
  uint64_t lost_samples() const;  // as Fast DDS counts them (SampleLostStatus)
  // After waking up for data, wait this long before taking, so one wake-up takes a batch.
  // Each wake-up is a futex round trip through the hypervisor here; batching 200 us
  // raised lossless throughput from ~13 k to ~20 k obs/s (bench/observation_delivery)
  // at the cost of that much latency. Off (0) by default: lock-step RL wants latency.
  void set_batch_wait(std::chrono::microseconds wait) { batch_wait_ = wait; }
  eprosima::fastdds::dds::DataReader* raw() { return reader_; }
  const std::string& topic_name() const { return topic_name_; }

 private:
  Participant& participant_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  eprosima::fastdds::dds::WaitSet wait_set_;
  std::string topic_name_;
  std::chrono::microseconds batch_wait_{0};
};

// One wait on several readers: wakes when any of them may have data. A lock-step answer
// comes on several topics (a step's result, the next observation, its path state) that
// arrive in either order: waiting on one of them alone sleeps through the others.
class AnyReaderWait {
 public:
  explicit AnyReaderWait(std::vector<ReaderCore*> readers);
  ~AnyReaderWait();
  AnyReaderWait(const AnyReaderWait&) = delete;
  AnyReaderWait& operator=(const AnyReaderWait&) = delete;
  // True when one of them may have data; false on timeout or stop.
  bool wait(std::chrono::nanoseconds timeout);

 private:
  std::vector<ReaderCore*> readers_;
  eprosima::fastdds::dds::WaitSet wait_set_;
};

template <class T>
class Reader {
 public:
  explicit Reader(Participant& participant,
                  std::string_view profile = reader_profile(TopicTraits<T>::traffic))
      : core_(participant, participant.topic<T>(), profile) {}

  // Calls on_sample(const Sample<T>&) for every sample available now, waiting up to
  // `timeout` for the first. Returns how many were delivered. One reused buffer:
  // on_sample must copy what it keeps.
  template <class OnSample>
  size_t take_each(OnSample&& on_sample, std::chrono::nanoseconds timeout,
                   size_t max_samples = static_cast<size_t>(-1)) {
    size_t delivered = 0;
    if (!take_ready(on_sample, delivered, max_samples) && delivered == 0) {
      if (!core_.wait_for_data(timeout)) return 0;
      take_ready(on_sample, delivered, max_samples);
    }
    return delivered;
  }

  // Waits up to `timeout` for one sample.
  bool take_one(Sample<T>& out, std::chrono::nanoseconds timeout) {
    return take_each([&](const Sample<T>& s) { out = s; }, timeout, 1) == 1;
  }

  size_t matched_writers() const { return core_.matched_writers(); }
  bool wait_for_writers(size_t count, std::chrono::milliseconds timeout) const {
    return core_.wait_for_writers(count, timeout);
  }
  uint64_t lost_samples() const { return core_.lost_samples(); }
  void set_batch_wait(std::chrono::microseconds wait) { core_.set_batch_wait(wait); }
  ReaderCore& core() { return core_; }

 private:
  // Takes what is there now. Returns true if anything was taken.
  template <class OnSample>
  bool take_ready(OnSample& on_sample, size_t& delivered, size_t max_samples) {
    bool took = false;
    eprosima::fastdds::dds::SampleInfo info;
    while (delivered < max_samples &&
           core_.raw()->take_next_sample(&buffer_.data, &info) ==
               eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      took = true;
      if (!info.valid_data) continue;  // disposal / liveliness notices carry no data
      buffer_.id = identity_of(info);
      on_sample(static_cast<const Sample<T>&>(buffer_));
      ++delivered;
    }
    return took;
  }

  ReaderCore core_;
  Sample<T> buffer_{};
};

}  // namespace vpf
