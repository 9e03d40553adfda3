#pragma once
// The one table of the cell vpf deploys to: a KUKA KR 6 R900 sixx whose TCP is corrected
// through RSI every 4 ms (IPO_FAST), with a USB camera on the tool. Both backends read it:
// the gateway's defaults (MotionLimits, EnvConfig, the RSI emulator's arm) and the
// simulation's realism profiles `kr6-rsi` (settle) and `kr6-rsi-stream`, so the two cannot
// drift apart. A test holds the shipped robot_gateway/config/gateway*.yaml to these rows.
//
// Two motion modes (docs/gateway.md §8):
// - settle: an action is one move; the step ends when the commands and the measured TCP have
//   arrived (within the settle tolerances), and the next frame is grabbed after that. The
//   paper's robot did this (145 steps in 31.7-35 s).
// - stream: a step lasts control_step_s; each action chains onto the previous goal while the
//   TCP still moves, and frames are taken while moving.

#include <string>
#include <string_view>

namespace vpf::gateway {

enum class MotionMode { kSettle, kStream };

std::string_view motion_mode_name(MotionMode mode);  // "settle" | "stream"
// "settle" | "stream"; anything else throws std::invalid_argument naming both.
MotionMode parse_motion_mode(std::string_view text);

struct CellParameters {
  MotionMode motion;
  double rsi_cycle_s;            // RSI's correction cycle
  double max_speed_m_s;          // TCP speed limit (the gateway allows at most 2 m/s)
  double max_accel_m_s2;         // TCP acceleration limit
  double max_turn_deg_s;         // the tool's turn about z (A): rate ...
  double max_turn_accel_deg_s2;  // ... and acceleration
  double settle_speed_m_s;       // settle: a step is done once the commanded TCP is this slow,
  double settle_distance_m;      // commands and measured TCP this close to the goal,
  double settle_turn_deg;        // and A this close to the goal's
  double step_timeout_s;         // settle: a step not done by then ends anyway
  double control_step_s;         // stream: one step's duration
  double servo_tau_s;            // the measured TCP (RIst) behind the set-point (RSol), first order
  int correction_delay_cycles;   // a correction of cycle k reaches RSol in cycle k + this
  double camera_latency_s;       // from the frame's exposure to the action that answers it
};

// The shipped gateway (gateway.yaml): slow, stopping per step, as the paper's robot.
inline constexpr CellParameters kKr6RsiSettle{
    .motion = MotionMode::kSettle,
    .rsi_cycle_s = 0.004,
    .max_speed_m_s = 0.25,
    .max_accel_m_s2 = 2.0,
    .max_turn_deg_s = 90,
    .max_turn_accel_deg_s2 = 720,
    .settle_speed_m_s = 0.002,
    .settle_distance_m = 0.0005,
    .settle_turn_deg = 0.1,
    .step_timeout_s = 2.0,
    .control_step_s = 0.032,
    .servo_tau_s = 0.012,
    .correction_delay_cycles = 2,
    .camera_latency_s = 0.022,
};

// The same arm and camera streaming (gateway_stream.yaml): one action per 32 ms control step,
// moving all the time. Faster limits: a policy's 15 mm per 32 ms step is 0.47 m/s.
inline constexpr CellParameters kKr6RsiStream = [] {
  CellParameters c = kKr6RsiSettle;
  c.motion = MotionMode::kStream;
  c.max_speed_m_s = 0.5;
  c.max_accel_m_s2 = 4.0;
  c.max_turn_deg_s = 240;
  c.max_turn_accel_deg_s2 = 2400;
  return c;
}();

// Where each value comes from (the paper, a manual, or [ours]), by field name.
struct CellSource {
  const char* field;
  const char* source;
};
const CellSource* kr6_cell_sources();  // ends with {nullptr, nullptr}

}  // namespace vpf::gateway
