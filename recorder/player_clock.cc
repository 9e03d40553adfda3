#include "recorder/player_clock.h"

#include <algorithm>
#include <thread>

#include "pipeline/clock.h"
#include "pipeline/demand.h"

namespace vpf::recorder {

int64_t SteadyTimeSource::now_ns() { return steady_clock_ns(); }
void SteadyTimeSource::sleep_for_ns(int64_t duration_ns) {
  std::this_thread::sleep_for(std::chrono::nanoseconds(duration_ns));
}

PlayerClock::PlayerClock(TimeSource& time, double rate) : time_(time), rate_(rate) {
  VPF_DEMAND(rate > 0, "a replay rate is positive");
  restart();
}

void PlayerClock::restart() {
  origin_ns_ = time_.now_ns();
  paused_at_ns_ = origin_ns_;
}

void PlayerClock::pause() {
  if (paused_) return;
  paused_ = true;
  paused_at_ns_ = time_.now_ns();
}

void PlayerClock::resume() {
  if (!paused_) return;
  paused_ = false;
  origin_ns_ += time_.now_ns() - paused_at_ns_;  // the pause did not move the recording on
}

int64_t PlayerClock::position_ns() const {
  const int64_t now_ns = paused_ ? paused_at_ns_ : time_.now_ns();
  return static_cast<int64_t>((now_ns - origin_ns_) * rate_);
}

int64_t PlayerClock::due_ns(int64_t position_ns) const {
  return origin_ns_ + static_cast<int64_t>(position_ns / rate_);
}

bool PlayerClock::sleep_until(int64_t position_ns, int64_t max_wait_ns) {
  if (paused_) {
    time_.sleep_for_ns(max_wait_ns);
    return false;
  }
  const int64_t wait_ns = due_ns(position_ns) - time_.now_ns();
  if (wait_ns <= 0) return true;
  time_.sleep_for_ns(std::min(wait_ns, max_wait_ns));
  return wait_ns <= max_wait_ns;
}

}  // namespace vpf::recorder
