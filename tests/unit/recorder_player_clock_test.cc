// The replay's pacing on a manual clock: the rate, pauses and long gaps, with no real sleep.
#include "recorder/player_clock.h"

#include <gtest/gtest.h>

#include <vector>

namespace vpf::recorder {
namespace {

// Time moves only when someone sleeps (the player) or the test says so.
class ManualTime : public TimeSource {
 public:
  int64_t now_ns() override { return now_ns_; }
  void sleep_for_ns(int64_t duration_ns) override {
    sleeps_ns.push_back(duration_ns);
    now_ns_ += duration_ns;
  }
  void advance_ns(int64_t duration_ns) { now_ns_ += duration_ns; }
  std::vector<int64_t> sleeps_ns;

 private:
  int64_t now_ns_ = 1'000'000'000;
};

constexpr int64_t kSecondNs = 1'000'000'000;
constexpr int64_t kPollNs = 20'000'000;

// Sleeps until `position_ns` is due, as the replay does: in steps of at most one poll period.
int64_t wait_for(PlayerClock& clock, ManualTime& time, int64_t position_ns) {
  const int64_t start_ns = time.now_ns();
  while (!clock.sleep_until(position_ns, kPollNs)) {
  }
  return time.now_ns() - start_ns;
}

TEST(PlayerClock, AMessageIsDueAtItsRecordedTimeDividedByTheRate) {
  ManualTime time;
  PlayerClock normal(time, 1.0);
  EXPECT_EQ(wait_for(normal, time, kSecondNs / 2), kSecondNs / 2);
  EXPECT_EQ(normal.position_ns(), kSecondNs / 2);
  ManualTime fast_time;
  PlayerClock fast(fast_time, 2.0);
  EXPECT_EQ(wait_for(fast, fast_time, kSecondNs), kSecondNs / 2);
  EXPECT_EQ(fast.position_ns(), kSecondNs);
  EXPECT_TRUE(fast.sleep_until(kSecondNs / 4, kPollNs)) << "a message already due waits no more";
}

TEST(PlayerClock, ALongGapIsSleptInPollPeriodsSoControlsAreSeen) {
  ManualTime time;
  PlayerClock clock(time, 1.0);
  wait_for(clock, time, 10 * kSecondNs);
  ASSERT_FALSE(time.sleeps_ns.empty());
  for (int64_t sleep_ns : time.sleeps_ns) EXPECT_LE(sleep_ns, kPollNs);
  EXPECT_EQ(time.sleeps_ns.size(), 500u);
}

TEST(PlayerClock, APauseStopsTheRecordingsTimeAndResumeGoesOnFromThere) {
  ManualTime time;
  PlayerClock clock(time, 1.0);
  time.advance_ns(kSecondNs);
  clock.pause();
  EXPECT_TRUE(clock.paused());
  time.advance_ns(30 * kSecondNs);
  EXPECT_EQ(clock.position_ns(), kSecondNs) << "paused: the recording's time stood still";
  EXPECT_FALSE(clock.sleep_until(kSecondNs, kPollNs)) << "nothing is due while paused";
  clock.resume();
  EXPECT_EQ(clock.position_ns(), kSecondNs);
  EXPECT_EQ(wait_for(clock, time, 2 * kSecondNs), kSecondNs) << "one more recorded second after the pause";
}

TEST(PlayerClock, RestartMakesPositionZeroDueAgainForALoop) {
  ManualTime time;
  PlayerClock clock(time, 1.0);
  wait_for(clock, time, 3 * kSecondNs);
  clock.restart();
  EXPECT_EQ(clock.position_ns(), 0);
  EXPECT_EQ(wait_for(clock, time, kSecondNs), kSecondNs);
}

}  // namespace
}  // namespace vpf::recorder
