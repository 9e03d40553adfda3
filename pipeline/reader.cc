#include "pipeline/reader.h"

#include <algorithm>
#include <thread>

#include <fastdds/dds/core/status/BaseStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include "pipeline/errors.h"

namespace vpf {

namespace dds = eprosima::fastdds::dds;

void ArrivalSignal::notify() {
  { std::lock_guard lock(mutex_); }  // a waiter between its check and its sleep holds the lock
  changed_.notify_all();
}

// Runs in Fast DDS's receive thread(s). `alive` is set once readers_ is, and cleared
// before the reader is deleted: under the lock, so the destructor waits for a callback
// in progress and no callback sees a half-built core.
class ReaderCore::Listener : public dds::DataReaderListener {
 public:
  explicit Listener(ReaderCore& core) : core_(core) {}
  void on_data_available(dds::DataReader*) override {
    std::lock_guard lock(mutex_);
    if (alive_) core_.pump();
  }
  void set_alive(bool alive) {
    std::lock_guard lock(mutex_);
    alive_ = alive;
  }

 private:
  ReaderCore& core_;
  std::mutex mutex_;
  bool alive_ = false;
};

ReaderCore::ReaderCore(Participant& participant, std::vector<Subscription> subscriptions, SampleSink& sink)
    : participant_(participant),
      sink_(sink),
      listener_(std::make_unique<Listener>(*this)),
      topic_name_(subscriptions.front().topic->get_name()) {
  for (size_t which = 0; which < subscriptions.size(); ++which) {
    const Subscription& s = subscriptions[which];
    dds::DataReader* reader = participant_.subscriber()->create_datareader_with_profile(
        s.topic, s.profile, listener_.get(), dds::StatusMask::data_available());
    if (reader) {
      readers_.push_back({reader, which});
    } else if (!s.optional) {
      delete_readers();
      throw InputError("could not create a DDS reader for " + s.topic->get_name() + " with profile '" + s.profile +
                       "'");
    }
  }
  listener_->set_alive(true);
  pump();  // what arrived (a TRANSIENT_LOCAL history) before the listener was alive
}

ReaderCore::~ReaderCore() {
  listener_->set_alive(false);
  delete_readers();
}

void ReaderCore::delete_readers() {
  for (const Subscribed& s : readers_) participant_.subscriber()->delete_datareader(s.reader);
  readers_.clear();
}

std::string batch_reader_profile_for(std::string_view profile) {
  if (profile == kMonitorReaderProfile) return std::string(kMonitorReaderProfile);
  return std::string(reader_profile(TrafficClass::batch_stream));
}

// Whoever announces samples sets pump_requested_; whoever holds pump_mutex_ takes until
// no announcement is left. A pump that finds the mutex held returns at once: the holder
// will see its announcement after unlocking. No thread ever blocks on pump_mutex_, so
// the receive thread (which may hold the DDS reader's own lock here) and the application
// (which takes that lock inside take_next_sample) cannot deadlock, and the samples of one
// writer enter the ring in order because one thread at a time takes them.
void ReaderCore::pump() {
  pump_requested_.store(true);
  size_t taken = 0;
  while (pump_requested_.load()) {
    std::unique_lock lock(pump_mutex_, std::try_to_lock);
    if (!lock.owns_lock()) break;
    pump_requested_.store(false);
    for (const Subscribed& s : readers_) taken += sink_.take_from_dds(*s.reader, s.which);
  }
  if (taken > 0) notify_arrival();
}

void ReaderCore::notify_arrival() {
  arrivals_.notify();
  std::lock_guard lock(observers_mutex_);
  for (ArrivalSignal* signal : observers_) signal->notify();
}

void ReaderCore::add_observer(ArrivalSignal* signal) {
  std::lock_guard lock(observers_mutex_);
  observers_.push_back(signal);
}

void ReaderCore::remove_observer(ArrivalSignal* signal) {
  std::lock_guard lock(observers_mutex_);
  observers_.erase(std::remove(observers_.begin(), observers_.end(), signal), observers_.end());
}

bool ReaderCore::wait_for_data(std::chrono::nanoseconds timeout) {
  if (sink_.has_ready()) return true;
  pump();  // samples a full ring left in DDS, should no arrival come to move them
  if (!arrivals_.wait_until([&] { return sink_.has_ready(); }, timeout)) return false;
  if (batch_wait_.count() > 0) std::this_thread::sleep_for(batch_wait_);
  return true;
}

AnyReaderWait::AnyReaderWait(std::vector<ReaderCore*> readers) : readers_(std::move(readers)) {
  for (ReaderCore* r : readers_) r->add_observer(&signal_);
}

AnyReaderWait::~AnyReaderWait() {
  for (ReaderCore* r : readers_) r->remove_observer(&signal_);
}

bool AnyReaderWait::wait(std::chrono::nanoseconds timeout) {
  auto any_ready = [&] {
    return std::any_of(readers_.begin(), readers_.end(), [](ReaderCore* r) { return r->has_ready(); });
  };
  if (any_ready()) return true;
  for (ReaderCore* r : readers_) r->pump();
  return signal_.wait_until(any_ready, timeout);
}

size_t ReaderCore::matched_writers() const {
  size_t count = 0;
  for (const Subscribed& s : readers_) {
    dds::SubscriptionMatchedStatus status;
    s.reader->get_subscription_matched_status(status);
    count += static_cast<size_t>(status.current_count);
  }
  return count;
}

bool ReaderCore::wait_for_writers(size_t count, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (matched_writers() < count) {
    if (stop_requested() || std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

uint64_t ReaderCore::lost_samples() const {
  uint64_t lost = 0;
  for (const Subscribed& s : readers_) {
    dds::SampleLostStatus status;
    s.reader->get_sample_lost_status(status);
    lost += static_cast<uint64_t>(status.total_count);
  }
  return lost;
}

}  // namespace vpf
