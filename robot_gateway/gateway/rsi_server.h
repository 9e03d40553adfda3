#pragma once
// The gateway's hard real-time half: one thread that answers every KUKA RSI cycle. It
// receives the controller's <Rob> datagram, parses it into a preallocated frame, feeds the
// newest motion command through the MotionLimiter (where every limit lives), formats the
// <Sen> reply into a fixed buffer and sends it back with the IPOC echoed verbatim. It never
// takes a lock, allocates, logs or touches DDS: commands come in and snapshots go out
// through LatestValue hand-offs, counters are atomics.
//
// Before the first datagram nothing is published; malformed datagrams and repeated IPOCs
// are dropped (no reply, so the controller counts a late cycle) and counted per kind.

#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include "robot_gateway/gateway/gateway_config.h"
#include "robot_gateway/gateway/latest_value.h"
#include "robot_gateway/rsi/motion_limiter.h"
#include "robot_gateway/rsi/rsi_message.h"

namespace vpf::gateway {

// DDS side -> cycle thread: move by (dx, dy) metres in the robot base frame. A new id is a
// new action; the same id again changes nothing.
struct MotionCommand {
  double dx_m = 0, dy_m = 0;
  double da_deg = 0;  // turn of the tool about z (A)
  std::uint64_t id = 0;
};

// Cycle thread -> everyone else: what the newest answered cycle saw and did.
struct CycleSnapshot {
  std::uint64_t cycle = 0;      // answered cycles so far (1 = the first)
  std::int64_t receive_ns = 0;  // steady clock when the <Rob> datagram arrived
  std::uint64_t ipoc = 0;
  CartesianPose actual;              // RIst
  std::array<double, 6> axis_deg{};  // AIPos (zeros when not sent)
  std::array<double, 6> axis_velocity_deg_s{};
  std::array<double, 6> axis_power_w{};  // |k I omega| when motor_power is configured
  double energy_j = 0;                   // accumulated since the gateway started
  bool has_axes = false, has_power = false;
  Correction correction;       // what this cycle's reply asked for
  MoveProgress move;           // the commanded and the measured TCP against the goal after this cycle
  double turn_rate_deg_s = 0;  // commanded A rate after this cycle
  std::uint64_t applied_command_id = 0;
  bool shutting_down = false;
};

enum class DropReason : int { kMalformed = 0, kOversized, kDuplicateIpoc, kCount };

struct RsiCounters {
  std::atomic<std::uint64_t> datagrams{0};  // everything received
  std::atomic<std::uint64_t> answered{0};   // replies sent
  std::atomic<std::uint64_t> send_failures{0};
  std::array<std::atomic<std::uint64_t>, static_cast<int>(DropReason::kCount)> dropped{};
  std::array<std::atomic<std::uint64_t>, 16> parse_errors{};  // by ParseError value
  std::atomic<std::uint64_t> max_handle_ns{0};                // receive -> reply sent, worst cycle
  std::atomic<std::uint64_t> ipoc_restarts{0};                // IPOC went backwards: a new RSI session
  std::atomic<std::uint64_t> watchdog_stops{0};               // goals dropped before reached: no action for watchdog_s
  std::uint64_t dropped_total() const;
};

class RsiServer {
 public:
  // Binds the UDP socket (throws InputError naming address:port when it cannot).
  RsiServer(const GatewayConfig& config);
  ~RsiServer();  // stops the cycle thread
  RsiServer(const RsiServer&) = delete;
  RsiServer& operator=(const RsiServer&) = delete;

  void start();  // spawns the cycle thread
  void stop();   // joins it; replies stop
  std::uint16_t port() const { return port_; }

  void command(const MotionCommand& c) { commands_.publish(c); }  // any thread
  void begin_shutdown() { shutdown_requested_.store(true); }      // any thread: come to rest

  std::uint64_t snapshot(CycleSnapshot& out) const { return snapshots_.read(out); }
  const RsiCounters& counters() const { return counters_; }
  // Set when the configured real-time priority / CPU pinning could not be applied.
  const std::string& scheduling_warning() const { return scheduling_warning_; }

 private:
  void cycle_loop();
  void apply_scheduling();
  void handle_datagram(const char* data, std::size_t size, std::int64_t receive_ns);
  void update_axes(const RobotFrame& frame, CycleSnapshot& s) const;

  GatewayConfig config_;
  int socket_ = -1;
  std::uint16_t port_ = 0;
  std::thread thread_;
  std::atomic<bool> stop_requested_{false}, shutdown_requested_{false};
  std::string scheduling_warning_;

  // Cycle-thread state; preallocated so a cycle does not allocate.
  MotionLimiter limiter_;
  RobotFrame frame_;
  std::array<char, 65536> receive_buffer_{};
  std::array<char, kMaxReplyBytes> reply_buffer_{};
  CycleSnapshot last_{};
  std::uint64_t last_command_id_ = 0;
  bool have_ipoc_ = false, shutdown_applied_ = false;
  alignas(16) std::array<unsigned char, 128> peer_storage_{};
  unsigned peer_length_ = 0;

  LatestValue<MotionCommand> commands_;
  LatestValue<CycleSnapshot> snapshots_;
  RsiCounters counters_;
};

}  // namespace vpf::gateway
