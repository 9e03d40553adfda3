#include "robot_gateway/rsi/kr6_cell.h"

#include <stdexcept>
#include <string>

namespace vpf::gateway {

std::string_view motion_mode_name(MotionMode mode) { return mode == MotionMode::kSettle ? "settle" : "stream"; }

MotionMode parse_motion_mode(std::string_view text) {
  if (text == "settle") return MotionMode::kSettle;
  if (text == "stream") return MotionMode::kStream;
  throw std::invalid_argument("motion must be settle or stream, got '" + std::string(text) + "'");
}

const CellSource* kr6_cell_sources() {
  static const CellSource sources[] = {
      {"rsi_cycle_s", "KUKA.RSI manual: RSI_ON(#RELATIVE, #IPO_FAST) corrects every 4 ms (robot_gateway/kuka/)"},
      {"max_speed_m_s",
       "settle: [ours] a safe first-deployment speed (the paper's LIN moves ran at 2 m/s); stream: [ours] above a "
       "policy's 15 mm per 32 ms (0.47 m/s)"},
      {"max_accel_m_s2", "[ours]: KUKA gives no Cartesian limit for RSI corrections; settle 2, stream 4 m/s^2"},
      {"max_turn_deg_s", "[ours]: well below a KR 6's A6 (~700 deg/s); stream: a 7.3 deg turn per 32 ms step"},
      {"max_turn_accel_deg_s2", "[ours]: full turn rate in 0.125 s (settle) or 0.1 s (stream)"},
      {"settle_speed_m_s", "[ours]: 2 mm/s, the TCP practically at rest"},
      {"settle_distance_m", "[ours]: 0.5 mm, a tenth of a 64 px image's pixel (1.5 mm)"},
      {"settle_turn_deg", "[ours]: 0.1 deg"},
      {"step_timeout_s", "[ours]: 8 x a 15 mm settle step"},
      {"control_step_s", "paper (section 2): the basic time step of 32 ms"},
      {"servo_tau_s", "[ours]: about 3 RSI cycles of following lag of the axis position control"},
      {"correction_delay_cycles",
       "KUKA.RSI manual: a correction sent in cycle k is interpolated in k + 1 and reaches the axes in k + 2"},
      {"camera_latency_s",
       "[ours] sum: USB camera transfer ~1 frame at 60 fps (17 ms) + CNN inference ~5 ms (docs/benchmarks.md)"},
      {nullptr, nullptr},
  };
  return sources;
}

}  // namespace vpf::gateway
