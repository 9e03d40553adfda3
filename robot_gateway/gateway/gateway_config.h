#pragma once
// Everything a deployed gateway is told by its gateway.yaml, as plain structs with the
// defaults a KR C4 with RSI in relative mode expects. load_gateway_config() is strict: an
// unknown key, a wrong type or a value out of range is one InputError naming the file, the
// line and the key, so a typo on the robot PC never silently falls back to a default.

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "robot_gateway/rsi/motion_limiter.h"

namespace vpf::gateway {

struct RsiConfig {
  std::string listen_address = "0.0.0.0";  // the robot PC's address on the RSI network
  std::uint16_t port = 49152;              // <PORT> of the RSI Ethernet config
  std::string sen_type = "ImFree";         // <SENTYPE>: the Type of our <Sen> reply
  int realtime_priority = 0;               // SCHED_FIFO priority of the cycle thread; 0: none
  int cpu = -1;                            // pin the cycle thread to this CPU; -1: any
  // Spin on the socket for this long around the moment the next <Rob> is due (one cycle
  // after the last) instead of sleeping in poll(): no wake-up latency from an idle CPU (on
  // a VM that is where the milliseconds come from). Spinning only around the due time keeps
  // a SCHED_FIFO thread clear of the kernel's real-time throttling. 0: always sleep.
  int busy_poll_us = 0;
  double controller_timeout_s = 1.0;  // no <Rob> for this long: "waiting for controller"
};

struct CameraConfig {
  // "none", a V4L2 device ("/dev/video0" or its index "0"), an image file (a still scene),
  // a video file (played in a loop): anything cv::VideoCapture / cv::imread open; or "dds":
  // frames from the vpf/camera_frame topic (a capture program, or `vpf sim --mode camera`).
  std::string source = "none";
  double fps = 30;            // frames grabbed per second (files: the playback rate)
  double yaw_offset_deg = 0;  // image "up" relative to the tool's A angle
  // Side of the square the camera sees on the workbench (measure it: a ruler under the
  // camera). A policy trained with another footprint is refused (vpf/env_info).
  double footprint_mm = 96;
  // No new frame for this long while an episode waits for one: the gateway brakes, ends
  // the episode as stopped and says why.
  double frame_timeout_s = 1.0;
};

struct EnvConfig {
  std::uint32_t env_id = 0;  // the env id this robot answers to on vpf/env_command
  // How a step moves the arm (the realism profiles' two cells, docs/realism.md):
  // "settle" (the paper's robot): a step ends when the commanded and the measured TCP have
  // settled on its goal, and the next observation is a frame grabbed after that;
  // "stream": a step ends after control_step_s, each action chains onto the previous goal
  // while the arm still moves, and frames are taken while moving.
  // The defaults are the KR 6 cell's in settle mode (robot_gateway/rsi/kr6_cell.h).
  std::string motion = "settle";
  double control_step_s = kKr6RsiSettle.control_step_s;      // stream: one step's duration (vpf sim's 32 ms)
  double step_timeout_s = kKr6RsiSettle.step_timeout_s;      // an action not reached within this: the step ends anyway
  double settle_speed_m_s = kKr6RsiSettle.settle_speed_m_s;  // an action counts as done once the TCP is this slow...
  double settle_distance_m = kKr6RsiSettle.settle_distance_m;  // ... and this close to its goal
  // Episode step limit (truncated); 0: as vpf sim, 3 x the path's length / 15 mm (at least
  // waypoints + 10), and 1000 without a path.
  std::uint32_t max_steps = 0;
  // Optional path (a vpf path CSV in workbench metres) for Eq. 9 rewards and Eq. 10
  // distances; the workbench origin in the robot base frame maps it onto the robot.
  std::string path;
  std::array<double, 2> workbench_origin_mm{0, 0};
  double off_track_m = 0.1;  // farther than this from the path: episode done
  // Who turns the tool (and camera) about z, as vpf sim --heading: "fixed" keeps A (the paper's
  // set-up); "follow" turns it to face each step's direction of travel, at most
  // max_turn_per_step_deg per step (vpf sim's default: 4 rad/s x 32 ms = 7.33 deg), so a policy
  // trained with the default --heading follow sees the images it learnt on; "action" applies the
  // action's dyaw_rad within the same per-step limit. Turns go through the motion limiter
  // (limits.max_turn_deg_s, max_turn_accel_deg_s2, a_range_deg).
  std::string heading = "fixed";
  double max_turn_per_step_deg = 7.3339;
  double settle_turn_deg = kKr6RsiSettle.settle_turn_deg;  // a step counts as done once A is this close to its goal too
  std::string robot = "kr6r900";  // advertised on vpf/env_info (a note, not a refusal: sim-to-real)
  // With a path, a reset first drives the TCP to the path's start (facing along it, or the
  // fixed view), as vpf sim starts its episodes there; false: episodes start where it stands.
  bool move_to_start = true;
  double approach_timeout_s = 60;  // not there by then: brake, end the episode, say why
};

struct PowerConfig {
  // Axis-side torque per motor ampere (k_t x gear ratio), Nm/A, per axis A1..A6. When set,
  // RSI's MACur currents become axis power |k_i I_i omega_i| on vpf/robot_state.
  std::optional<std::array<double, 6>> axis_torque_nm_per_a;
};

struct GatewayConfig {
  RsiConfig rsi;
  MotionLimits limits;
  CameraConfig camera;
  EnvConfig env;
  PowerConfig power;
  std::uint32_t state_every_cycles = 1;  // publish vpf/robot_state every N RSI cycles
  std::string source_file;               // where this came from, for messages
};

// Throws vpf::InputError ("FILE:LINE: key: what is wrong").
GatewayConfig load_gateway_config(const std::string& path);
GatewayConfig parse_gateway_config(const std::string& yaml_text, const std::string& source_name);

}  // namespace vpf::gateway
