#pragma once
// The replay's clock (as rosbag2's player clock): maps a recording's time (position since its
// first played message) onto the player's time, at a rate, standing still while paused. Time
// itself is injected (TimeSource), so the pacing is tested with a manual clock, without sleeping.

#include <cstdint>

namespace vpf::recorder {

class TimeSource {
 public:
  virtual ~TimeSource() = default;
  virtual int64_t now_ns() = 0;
  virtual void sleep_for_ns(int64_t duration_ns) = 0;
};

// The process's steady clock, and real sleeps.
class SteadyTimeSource : public TimeSource {
 public:
  int64_t now_ns() override;
  void sleep_for_ns(int64_t duration_ns) override;
};

class PlayerClock {
 public:
  // Position 0 is due now; `rate` 2 plays twice as fast.
  PlayerClock(TimeSource& time, double rate);

  void restart();  // position 0 is due now (each loop of a looping replay)
  void pause();    // the recording's time stands still until resume()
  void resume();
  bool paused() const { return paused_; }

  // The recording time reached now.
  int64_t position_ns() const;
  // Waits until `position_ns` is due, but at most `max_wait_ns` (so that a caller can look
  // at its controls during a long gap). True once it is due; false while paused.
  bool sleep_until(int64_t position_ns, int64_t max_wait_ns);
  TimeSource& time() { return time_; }

 private:
  int64_t due_ns(int64_t position_ns) const;

  TimeSource& time_;
  double rate_;
  int64_t origin_ns_ = 0;  // when position 0 was (is) due, pauses added
  bool paused_ = false;
  int64_t paused_at_ns_ = 0;
};

}  // namespace vpf::recorder
