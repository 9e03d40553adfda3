#pragma once
// The unit that crosses from DDS to the file (rosbag2 style): a topic's raw bytes
// with the times and sequence number DDS gave them.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

namespace vpf::recorder {

struct RecordedMessage {
  size_t topic_index = 0;        // into the recorder's topic list
  uint64_t sequence = 0;         // the DDS writer's sequence number
  uint64_t log_time_ns = 0;      // reception (system clock)
  uint64_t publish_time_ns = 0;  // the writer's source timestamp
  std::vector<uint8_t> cdr;
};

// Bounded: a full queue blocks the DDS reader threads, and reliable writers then
// wait, so a slow disk slows the publishers down instead of losing samples.
class MessageQueue {
 public:
  explicit MessageQueue(size_t capacity) : capacity_(capacity) {}

  void push(RecordedMessage&& message) {
    std::unique_lock lock(mutex_);
    not_full_.wait(lock, [&] { return queue_.size() < capacity_ || closed_; });
    if (closed_) return;
    queue_.push_back(std::move(message));
    not_empty_.notify_one();
  }

  // Moves everything queued into `out` (appending), waiting up to `timeout` for the first.
  template <class Duration>
  size_t pop_all(std::deque<RecordedMessage>& out, Duration timeout) {
    std::unique_lock lock(mutex_);
    not_empty_.wait_for(lock, timeout, [&] { return !queue_.empty() || closed_; });
    const size_t count = queue_.size();
    for (auto& m : queue_) out.push_back(std::move(m));
    queue_.clear();
    not_full_.notify_all();
    return count;
  }

  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    not_full_.notify_all();
    not_empty_.notify_all();
  }

 private:
  size_t capacity_;
  std::mutex mutex_;
  std::condition_variable not_full_, not_empty_;
  std::deque<RecordedMessage> queue_;
  bool closed_ = false;
};

}  // namespace vpf::recorder
