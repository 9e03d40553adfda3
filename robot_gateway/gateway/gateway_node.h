#pragma once
// The gateway's DDS half: the real robot as a twin of `vpf sim --mode env`. It answers
// vpf/env_command resets, publishes the camera picture as vpf/observation (stamped with the
// RSI pose at grab time), turns the vpf/action for the current step into a motion command
// for the RSI cycle thread, waits until the TCP has settled, then publishes vpf/step_result
// and the next observation. vpf/robot_state goes out every `state_every_cycles` cycles
// from a thread of its own, so a slow robot_state reader (a reliable writer waits for it)
// never stalls the episode; it just thins out the state stream.
// Only LatestValue hand-offs connect these threads to the RSI cycle thread.

#include <atomic>
#include <cstdint>
#include <thread>
#include <memory>
#include <optional>

#include "pipeline/conventions.h"
#include "pipeline/participant.h"
#include "pipeline/reader.h"
#include "pipeline/writer.h"
#include "robot_gateway/gateway/frame_source.h"
#include "robot_gateway/gateway/gateway_config.h"
#include "robot_gateway/gateway/rsi_server.h"
#include "task/episode_tracker.h"
#include "task/path/path.h"

namespace vpf::gateway {

struct NodeCounters {
  std::uint64_t episodes = 0, steps = 0, stale_actions = 0, invalid_actions = 0;
  std::uint64_t refused_resets = 0, ignored_turns = 0, step_timeouts = 0, robot_states = 0, camera_stops = 0;
};

// What this gateway advertises on vpf/env_info, from its config.
Conventions gateway_conventions(const GatewayConfig& config);
// The episode rules (Eq. 9/10 scoring, progress, ends) the gateway scores a path with: the
// simulation's (task/episode_tracker.h), with the gateway's off-track limit and step limit.
task::EpisodeRules gateway_episode_rules(const GatewayConfig& config, std::uint32_t max_steps);
// An episode's step limit: the reset's, else env.max_steps, else the task's default for the
// path (as vpf sim), else 1000 without a path.
std::uint32_t gateway_max_steps(const GatewayConfig& config, std::uint32_t reset_max_steps, const task::Path* path);
// "train", "test", "generated:S" or a CSV file, in travel order (task/path_spec.h, no reach
// limit: the controller's workspace box is the limit here). Throws InputError.
task::Path load_gateway_path(const std::string& spec, int direction);

class GatewayNode {
 public:
  GatewayNode(const GatewayConfig& config, Participant& participant, RsiServer& rsi, FrameSource* camera);
  ~GatewayNode();

  // One pass: commands, actions, step completion, robot state. Waits at most ~2 ms.
  void poll();
  bool closed() const { return closed_; }   // a COMMAND_CLOSE arrived
  void end_episode_stopped();               // shutdown: a running episode ends as STOPPED
  void flush();
  NodeCounters counters() const {
    NodeCounters c = counters_;
    c.robot_states = robot_states_.load();
    return c;
  }
  bool running() const { return phase_ != Phase::kIdle; }

 private:
  enum class Phase { kIdle, kApproach, kAwaitAction, kMoving, kAwaitFrame };
  struct StartPose {
    Eigen::Vector2d position_m;  // workbench
    double yaw_rad;              // of image up, workbench frame
  };

  bool for_me(std::uint32_t env_id) const;
  void handle_commands(std::chrono::nanoseconds timeout);
  void begin_episode(const msg::EnvCommand& reset);
  void handle_actions(std::chrono::nanoseconds timeout);
  void check_motion();
  bool settled(const CycleSnapshot& s) const;  // the last command applied and come to rest
  static StartPose start_pose(const task::Path& path, const std::string& heading);
  void continue_approach();
  void fail_approach();
  void start_scoring();
  // The turn of a step about z, radians (env.heading; see the .cc).
  double turn_for(const Eigen::Vector2d& step_workbench_m, double dyaw_rad, double camera_yaw_rad) const;
  void finish_step(const CycleSnapshot& pose);
  bool publish_observation();
  void check_camera_alive();  // no new frame for camera.frame_timeout_s: brake, end the episode
  void refuse_reset(const std::string& why);
  void publish_env_info();
  void publish_robot_state();
  void state_loop();
  void end_episode(msg::EndReason reason);
  msg::Episode episode_message(msg::EpisodeEvent event) const;  // the fields BEGIN and END share
  msg::TcpPose tcp_message(const CycleSnapshot& s) const;
  void publish_path_state(const msg::StepKey& key, int64_t stamp_ns, const msg::TcpPose& tcp);
  Eigen::Vector2d to_workbench_m(const CartesianPose& p) const;

  GatewayConfig config_;
  RsiServer& rsi_;
  FrameSource* camera_;  // null: no camera, so no episodes (robot state only)
  Writer<msg::Observation> observation_writer_;
  Writer<msg::StepResult> step_result_writer_;
  Writer<msg::PathState> path_state_writer_;  // only with a path (env.path or the reset's)
  Writer<msg::RobotState> robot_state_writer_;
  Writer<msg::Episode> episode_writer_;
  Writer<msg::EnvInfo> env_info_writer_;
  std::string refused_;  // the last refusal, for vpf/env_info
  Reader<msg::Action> actions_;
  Reader<msg::EnvCommand> commands_;
  std::unique_ptr<msg::Observation> observation_;  // 12 KB: reused

  Phase phase_ = Phase::kIdle;
  bool closed_ = false;
  std::uint32_t episode_ = 0, next_episode_ = 0, step_ = 0, max_steps_ = 0;
  msg::EnvCommand reset_;
  bool has_path_ = false;          // env.path or the reset's: then tracker_ scores each step
  task::Path path_;                // in travel order
  task::EpisodeTracker tracker_;
  StartPose approach_;
  std::int64_t approach_start_ns_ = 0;
  std::string path_spec_;
  std::uint64_t command_id_ = 0;
  std::uint64_t watchdog_stops_seen_ = 0;  // to warn when a step is cut short
  double step_energy_start_j_ = 0;
  std::int64_t move_start_ns_ = 0, settled_ns_ = 0, episode_start_ns_ = 0;
  double episode_energy_start_j_ = 0, total_reward_ = 0, distance_sum_m_ = 0;
  std::uint64_t last_state_cycle_ = 0;                  // state thread only
  std::atomic<std::uint64_t> state_key_{0};              // episode << 32 | step, for robot_state
  std::atomic<double> state_energy_start_j_{0};
  std::atomic<std::uint64_t> robot_states_{0};
  std::atomic<bool> stop_state_{false};
  std::thread state_thread_;
  msg::EndReason pending_end_ = msg::END_NONE;
  NodeCounters counters_;
};

}  // namespace vpf::gateway
