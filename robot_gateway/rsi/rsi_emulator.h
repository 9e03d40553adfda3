#pragma once
// A simulated KUKA controller speaking RSI over real UDP: the test peer of the gateway, and a
// stand-in for users without a robot. Like the real controller it sends a <Rob> datagram at
// fixed absolute deadlines (clock_nanosleep TIMER_ABSTIME), expects the reply with the same
// IPOC before the next cycle's deadline, applies on-time RKorr corrections (relative mode)
// to a simulated arm, and stops after `timeout_cycles` consecutive cycles without an
// on-time reply (RSI's timeout stop). Replies that come later are counted, never applied.
//
// The arm, as a KR 6 with RSI at 4 ms moves (the kr6-rsi cell, docs/realism.md): an on-time
// correction of cycle k enters the set-point (RSol) in cycle k + correction_delay_cycles (the
// controller interpolates it in k + 1, the axes get it in k + 2), and the measured TCP (RIst)
// follows the set-point with a first-order lag of servo_tau_s. Each <Rob> carries both.
// servo_tau_s = 0 and a delay of at most 1 cycle give an ideal arm (RIst = RSol, next cycle).

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "robot_gateway/rsi/arm_model.h"
#include "robot_gateway/rsi/kr6_cell.h"
#include "robot_gateway/rsi/rsi_message.h"

namespace vpf::gateway {

struct EmulatorConfig {
  double cycle_s = 0.004;
  std::string gateway_host = "127.0.0.1";  // numeric IPv4 only
  std::uint16_t port = 49152;              // where the gateway listens
  int timeout_cycles = 100;                // consecutive missed replies before the stop
  CartesianPose start_tcp{500, 0, 800, 180, 0, 180};
  std::uint64_t ipoc_start = 1000;  // KSS advances IPOC by the cycle in ms
  bool fuzz = false;                // send malformed datagrams between valid ones
  int fuzz_every = 3;               // one malformed datagram every this many cycles
  std::uint64_t seed = 1;
  // The real controller's cycle is hard real-time; SCHED_FIFO at this priority makes the
  // emulator's own timing trustworthy under load (0: normal scheduling). Needs CAP_SYS_NICE;
  // without it the emulator runs anyway and says so in EmulatorStats::scheduling_warning.
  int realtime_priority = 0;
  // The arm (arm_model.h); the defaults are the KR 6 cell's (kr6_cell.h).
  double servo_tau_s = kKr6RsiSettle.servo_tau_s;                       // RIst behind RSol; 0 = none
  int correction_delay_cycles = kKr6RsiSettle.correction_delay_cycles;  // reply of k -> RSol in k + this
};

struct EmulatorStats {
  std::uint64_t cycles = 0;         // valid datagrams sent
  std::uint64_t replies = 0;        // on time, right IPOC (applied)
  std::uint64_t late = 0;           // cycles with no on-time reply
  std::uint64_t stale_replies = 0;  // replies for an earlier cycle's IPOC (arrived too late)
  std::uint64_t wrong_ipoc = 0;     // replies with an IPOC never sent
  std::uint64_t bad_replies = 0;    // replies that do not parse
  std::uint64_t fuzz_sent = 0;
  bool stopped_by_timeout = false;
  double max_abs_correction_mm = 0;                                   // largest |RKorr X/Y/Z| applied
  double latency_p50_us = 0, latency_p99_us = 0, latency_max_us = 0;  // send -> on-time reply
  std::string scheduling_warning;
};

class RsiEmulator {
 public:
  explicit RsiEmulator(EmulatorConfig config);  // throws std::invalid_argument on bad config
  ~RsiEmulator();
  RsiEmulator(const RsiEmulator&) = delete;
  RsiEmulator& operator=(const RsiEmulator&) = delete;

  // Runs up to `cycles` cycles (blocking), or until the timeout stop or stop().
  // Throws std::runtime_error when the socket cannot be set up.
  EmulatorStats run(std::uint64_t cycles);

  void stop() { stop_requested_ = true; }                            // thread-safe; ends run() within a cycle
  const CartesianPose& tcp() const { return arm_.measured(); }       // the measured TCP (RIst) after run()
  const CartesianPose& setpoint() const { return arm_.setpoint(); }  // RSol after run()

 private:
  EmulatorConfig config_;
  ArmModel arm_;
  int socket_ = -1;
  std::atomic<bool> stop_requested_{false};
};

}  // namespace vpf::gateway
