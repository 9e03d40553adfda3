#pragma once
// Typed DDS reader for one vpf topic. Samples are taken in Fast DDS's own receive
// thread (a listener) into a small ring of ready samples, and the application takes
// them from the ring; each keeps its identity (writer GUID, sequence number, stamps).
//
// Why not a wait set and take() in the application thread (vpf did that first): the
// application's take and the receive thread's insert then fight over the DDS reader's
// lock for every sample, and every sample is a wake-up through the hypervisor. The
// bare listener in bench/observation_delivery reached 40 k obs/s where that reached
// 17-19 k. The ring keeps the pull API and its back-pressure: when it is full the
// listener leaves samples in the DDS history, which fills, and reliable writers wait.
// Waits go in slices of kStopPollInterval so SIGINT/SIGTERM end them cleanly.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <fastrtps/types/TypesBase.h>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "pipeline/participant.h"
#include "pipeline/sample_identity.h"
#include "pipeline/stop.h"

namespace vpf {

// A generation counter that waiters watch: producers bump it, waiters wake on a change.
class ArrivalSignal {
 public:
  void notify();
  // Waits until ready() holds, up to `timeout`, in stop-aware slices. ready() is
  // evaluated under the signal's lock, so a notify between check and sleep is not lost.
  template <class Ready>
  bool wait_until(Ready&& ready, std::chrono::nanoseconds timeout);

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
};

// What the typed layer gives the core: where samples taken from DDS go.
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  // Takes from DDS reader `which` (the core's subscriptions, in order) while there is room;
  // returns how many samples became ready to the application.
  virtual size_t take_from_dds(eprosima::fastdds::dds::DataReader& reader, size_t which) = 0;
  virtual bool has_ready() const = 0;
};

// One DDS reader per subscription (a topic and, for vpf/observation, its batch topic),
// one listener and one pump for all of them.
struct Subscription {
  eprosima::fastdds::dds::Topic* topic;
  std::string profile;
  // A batch topic is optional: where DDS Security does not permit it (permissions written
  // before it existed), the reader reads its main topic alone.
  bool optional = false;
};

class ReaderCore {
 public:
  ReaderCore(Participant& participant, std::vector<Subscription> subscriptions, SampleSink& sink);
  ~ReaderCore();
  ReaderCore(const ReaderCore&) = delete;
  ReaderCore& operator=(const ReaderCore&) = delete;

  // True when samples are ready in the ring; false on timeout or stop.
  bool wait_for_data(std::chrono::nanoseconds timeout);
  bool has_ready() const { return sink_.has_ready(); }
  // Moves what DDS holds into the ring. Called by the listener on each arrival and by
  // the application when it freed ring slots. Never blocks on another pump: whoever
  // holds the pump takes what the others announced (see reader.cc).
  void pump();
  size_t matched_writers() const;  // over all subscriptions
  bool wait_for_writers(size_t count, std::chrono::milliseconds timeout) const;
  uint64_t lost_samples() const;  // as Fast DDS counts them (SampleLostStatus), summed
  // After waking up for data, wait this long before taking, so one wake-up takes a batch
  // (latency does not matter to a recorder). Off (0) by default: lock-step RL wants latency.
  void set_batch_wait(std::chrono::microseconds wait) { batch_wait_ = wait; }
  eprosima::fastdds::dds::DataReader* raw() { return readers_.front().reader; }
  const std::string& topic_name() const { return topic_name_; }

  // AnyReaderWait's signal is told of every arrival too.
  void add_observer(ArrivalSignal* signal);
  void remove_observer(ArrivalSignal* signal);

 private:
  class Listener;
  void notify_arrival();
  void delete_readers();

  Participant& participant_;
  SampleSink& sink_;
  std::unique_ptr<Listener> listener_;
  struct Subscribed {
    eprosima::fastdds::dds::DataReader* reader;
    size_t which;  // index into the constructor's subscriptions (an optional one may be missing)
  };
  std::vector<Subscribed> readers_;
  std::string topic_name_;
  std::chrono::microseconds batch_wait_{0};
  std::atomic<bool> pump_requested_{false};
  std::mutex pump_mutex_;
  ArrivalSignal arrivals_;
  std::mutex observers_mutex_;
  std::vector<ArrivalSignal*> observers_;
};

// One wait on several readers: wakes when any of them has data. A lock-step answer
// comes on several topics (a step's result, the next observation, its path state) that
// arrive in either order: waiting on one of them alone sleeps through the others.
class AnyReaderWait {
 public:
  explicit AnyReaderWait(std::vector<ReaderCore*> readers);
  ~AnyReaderWait();
  AnyReaderWait(const AnyReaderWait&) = delete;
  AnyReaderWait& operator=(const AnyReaderWait&) = delete;
  // True when one of them has data; false on timeout or stop.
  bool wait(std::chrono::nanoseconds timeout);

 private:
  std::vector<ReaderCore*> readers_;
  ArrivalSignal signal_;
};

// Batch topics (pipeline/topics.h BatchTopic): a reader of T reads them too and hands
// out their elements as samples of T, numbered like the writer's own samples would be.
template <class T>
constexpr bool has_batch_topic = !std::is_void_v<typename BatchTopic<T>::type>;

struct NoBatch {};
template <class T>
using BatchBuffer = std::conditional_t<has_batch_topic<T>, typename BatchTopic<T>::type, NoBatch>;

template <class T>
constexpr size_t batch_capacity = has_batch_topic<T> ? msg::OBSERVATION_BATCH_SIZE : 0;

// Element i of a batch gets the batch's writer, stamps and sequence first_sequence + i.
template <class F>
void for_each_in_batch(msg::ObservationBatch& batch, const eprosima::fastdds::dds::SampleInfo& info, F&& f) {
  SampleIdentity id = identity_of(info);
  const uint32_t count = std::min<uint32_t>(batch.count(), msg::OBSERVATION_BATCH_SIZE);
  for (uint32_t i = 0; i < count; ++i) {
    id.sequence_number = batch.first_sequence() + i;
    f(batch.observations()[i], id);
  }
}

// Takes up to `max_samples` from `reader` on loan and calls f(T&, const SampleInfo&) for
// each one that carries data; returns how many were taken (0: nothing there). A plain type
// (fixed size, its memory layout its CDR: every IDL type of vpf's but the recorder's raw
// bytes) is read in place in the DDS history's payload, so a 99 KB batch is not copied
// into a buffer first. The loans go back when f returns (or throws).
template <class T, class F>
int32_t take_on_loan(eprosima::fastdds::dds::DataReader& reader, int32_t max_samples, F&& f) {
  eprosima::fastdds::dds::LoanableSequence<T> data;
  eprosima::fastdds::dds::SampleInfoSeq infos;
  if (reader.take(data, infos, max_samples) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) return 0;
  struct ReturnLoan {
    eprosima::fastdds::dds::DataReader& reader;
    eprosima::fastdds::dds::LoanableSequence<T>& data;
    eprosima::fastdds::dds::SampleInfoSeq& infos;
    ~ReturnLoan() { reader.return_loan(data, infos); }
  } give_back{reader, data, infos};
  const int32_t taken = infos.length();
  for (int32_t i = 0; i < taken; ++i)
    if (infos[i].valid_data) f(data[i], infos[i]);  // disposal / liveliness notices carry no data
  return taken;
}

// The subscriptions of a reader of T: T's topic with `profile`, and its batch topic with
// the batch class's profile (the monitor's best-effort profile when `profile` is that).
std::string batch_reader_profile_for(std::string_view profile);
template <class T>
std::vector<Subscription> subscriptions_of(Participant& participant, std::string_view profile) {
  std::vector<Subscription> subscriptions{{participant.topic<T>(), std::string(profile)}};
  if constexpr (has_batch_topic<T>)
    subscriptions.push_back(
        {participant.topic<typename BatchTopic<T>::type>(), batch_reader_profile_for(profile), true});
  return subscriptions;
}

// Fixed slots filled by one producer at a time (the pump holder) and emptied by the
// application. A slot is published only once fully written, and refilled only after
// the application popped it, so neither side copies a sample under the lock.
template <class T>
class SampleRing {
 public:
  explicit SampleRing(size_t capacity) : slots_(capacity) {}
  Sample<T>* free_slot() {
    std::lock_guard lock(mutex_);
    return tail_ - head_ < slots_.size() ? &slots_[tail_ % slots_.size()] : nullptr;
  }
  void publish() {
    std::lock_guard lock(mutex_);
    ++tail_;
  }
  size_t free_slots() {
    std::lock_guard lock(mutex_);
    return slots_.size() - static_cast<size_t>(tail_ - head_);
  }
  Sample<T>* front() {
    std::lock_guard lock(mutex_);
    return head_ != tail_ ? &slots_[head_ % slots_.size()] : nullptr;
  }
  // Frees the front slot. True if the ring was full (the listener may have left samples in DDS).
  bool pop() {
    std::lock_guard lock(mutex_);
    const bool was_full = tail_ - head_ == slots_.size();
    ++head_;
    return was_full;
  }
  bool empty() const {
    std::lock_guard lock(mutex_);
    return head_ == tail_;
  }

 private:
  std::vector<Sample<T>> slots_;
  uint64_t head_ = 0, tail_ = 0;
  mutable std::mutex mutex_;
};

// Ready samples a reader holds beside the DDS history. Enough to cover a wake-up's
// worth of a fast stream and a whole batch; memory is capacity x sizeof(T) (64 x 12 KB
// for observations).
constexpr size_t kReaderRingSlots = 64;

template <class T>
class Reader : private SampleSink {
 public:
  // Reads T's topic and, if T has one, its batch topic (BatchTopic<T>).
  explicit Reader(Participant& participant, std::string_view profile = reader_profile(TopicTraits<T>::traffic))
      : ring_(kReaderRingSlots), core_(participant, subscriptions_of<T>(participant, profile), *this) {}
  // A topic whose type support is the caller's (the recorder's raw bytes); no batch topic.
  Reader(Participant& participant, eprosima::fastdds::dds::Topic* topic, std::string_view profile)
      : ring_(kReaderRingSlots), core_(participant, {{topic, std::string(profile)}}, *this) {}

  // Calls on_sample(Sample<T>&) for every sample available now, waiting up to `timeout`
  // for the first. Returns how many were delivered. The sample lives in a ring slot that
  // is refilled afterwards: on_sample copies (or moves out) what it keeps.
  template <class OnSample>
  size_t take_each(OnSample&& on_sample, std::chrono::nanoseconds timeout,
                   size_t max_samples = static_cast<size_t>(-1)) {
    size_t delivered = take_ready(on_sample, max_samples);
    if (delivered == 0 && max_samples > 0 && core_.wait_for_data(timeout))
      delivered = take_ready(on_sample, max_samples);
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
  template <class OnSample>
  size_t take_ready(OnSample& on_sample, size_t max_samples) {
    size_t delivered = 0;
    while (delivered < max_samples) {
      Sample<T>* sample = ring_.front();
      if (sample == nullptr) break;
      on_sample(*sample);
      ++delivered;
      if (ring_.pop()) core_.pump();  // the listener stopped at a full ring: refill it
    }
    return delivered;
  }

  size_t take_from_dds(eprosima::fastdds::dds::DataReader& reader, size_t which) override {
    if constexpr (has_batch_topic<T>) {
      if (which == 1) return take_batches(reader);
    }
    size_t taken = 0;
    eprosima::fastdds::dds::SampleInfo info;
    while (Sample<T>* slot = ring_.free_slot()) {
      if (reader.take_next_sample(&slot->data, &info) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) break;
      if (!info.valid_data) continue;  // disposal / liveliness notices carry no data
      slot->id = identity_of(info);
      ring_.publish();
      ++taken;
    }
    return taken;
  }
  // A batch is taken only when the ring has room for all of it; its observations are
  // copied once, from the loaned batch into the slots.
  size_t take_batches(eprosima::fastdds::dds::DataReader& reader) {
    size_t taken = 0;
    while (true) {
      const auto batches = static_cast<int32_t>(ring_.free_slots() / batch_capacity<T>);
      if (batches == 0) break;
      const int32_t got = take_on_loan<BatchBuffer<T>>(reader, batches, [&](BatchBuffer<T>& batch, const auto& info) {
        for_each_in_batch(batch, info, [&](const T& data, const SampleIdentity& id) {
          Sample<T>* slot = ring_.free_slot();
          slot->data = data;
          slot->id = id;
          ring_.publish();
          ++taken;
        });
      });
      if (got == 0) break;
    }
    return taken;
  }
  bool has_ready() const override { return !ring_.empty(); }

  SampleRing<T> ring_;  // before core_: the listener may fill it as soon as core_ exists
  ReaderCore core_;
};

// Push variant for streams at full rate: on_sample(T& data, const SampleIdentity& id) runs
// in Fast DDS's receive thread for every sample, in order, with no hand-off to another
// thread (the bare listener's speed). `data` is valid only during the call (for vpf's IDL
// types it is the DDS history's own payload, on loan: no copy); copy or move out what you
// keep. on_sample must be quick: while it runs, this participant receives nothing else. A
// slow on_sample (a full recorder queue) holds the samples back in DDS, and reliable
// writers wait. The callback starts as soon as the constructor returns and never runs
// after the destructor returned.
template <class T>
class CallbackReader : private SampleSink {
 public:
  using OnSample = std::function<void(T& data, const SampleIdentity& id)>;
  CallbackReader(Participant& participant, OnSample on_sample,
                 std::string_view profile = reader_profile(TopicTraits<T>::traffic))
      : on_sample_(std::move(on_sample)), core_(participant, subscriptions_of<T>(participant, profile), *this) {}
  CallbackReader(Participant& participant, eprosima::fastdds::dds::Topic* topic, OnSample on_sample,
                 std::string_view profile)
      : on_sample_(std::move(on_sample)), core_(participant, {{topic, std::string(profile)}}, *this) {}

  size_t matched_writers() const { return core_.matched_writers(); }
  bool wait_for_writers(size_t count, std::chrono::milliseconds timeout) const {
    return core_.wait_for_writers(count, timeout);
  }
  uint64_t lost_samples() const { return core_.lost_samples(); }
  uint64_t delivered() const { return delivered_.load(); }

 private:
  static constexpr int32_t kLoansPerTake = 16;

  size_t take_from_dds(eprosima::fastdds::dds::DataReader& reader, size_t which) override {
    if constexpr (has_batch_topic<T>) {
      if (which == 1) {
        while (take_on_loan<BatchBuffer<T>>(reader, kLoansPerTake, [&](BatchBuffer<T>& batch, const auto& info) {
          for_each_in_batch(batch, info, [&](T& data, const SampleIdentity& id) { deliver(data, id); });
        })) {
        }
        return 0;
      }
    }
    if (reader.type()->is_plain()) {
      while (take_on_loan<T>(reader, kLoansPerTake, [&](T& data, const eprosima::fastdds::dds::SampleInfo& info) {
        deliver(data, identity_of(info));
      })) {
      }
      return 0;
    }
    // Not plain (the recorder's raw bytes): one buffer, reused, whose contents on_sample may move out.
    eprosima::fastdds::dds::SampleInfo info;
    while (reader.take_next_sample(&buffer_, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      if (info.valid_data) deliver(buffer_, identity_of(info));
    return 0;  // nothing waits in a ring
  }
  void deliver(T& data, const SampleIdentity& id) {
    on_sample_(data, id);
    delivered_.fetch_add(1);
  }
  bool has_ready() const override { return false; }

  OnSample on_sample_;
  T buffer_{};
  std::atomic<uint64_t> delivered_{0};
  ReaderCore core_;  // last: destroyed first, so no callback outlives the members above
};

template <class Ready>
bool ArrivalSignal::wait_until(Ready&& ready, std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::unique_lock lock(mutex_);
  while (!ready()) {
    if (stop_requested()) return false;
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return false;
    changed_.wait_until(lock, std::min(deadline, now + kStopPollInterval));
  }
  return true;
}

}  // namespace vpf
