#pragma once
// The real robot as an env_server backend (env_server/env_backend.h): a reset drives the
// TCP to the path's start (env.move_to_start), an observation is a camera frame grabbed
// after the last step settled (stamped with the pose it was taken at), and an action
// becomes a motion command for the RSI cycle thread that finishes once the TCP has settled.
// With a path, steps are scored by the simulation's own rules (task/episode_tracker.h).
// vpf/robot_state goes out every `state_every_cycles` cycles from a thread of its own, so a
// slow robot_state reader (a reliable writer waits for it) never stalls the episode; it
// just thins out the state stream. Only LatestValue hand-offs connect these threads to the
// RSI cycle thread.

#include <atomic>
#include <cstdint>
#include <thread>

#include "env_server/env_backend.h"
#include "pipeline/participant.h"
#include "pipeline/writer.h"
#include "robot_gateway/gateway/frame_source.h"
#include "robot_gateway/gateway/gateway_config.h"
#include "robot_gateway/gateway/rsi_server.h"
#include "task/episode_tracker.h"
#include "task/path/path.h"

namespace vpf::gateway {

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

struct BackendCounters {
  std::uint64_t ignored_turns = 0, step_timeouts = 0, camera_stops = 0, robot_states = 0;
};

class GatewayBackend : public env::EnvBackend {
 public:
  // camera: null means no camera, so resets are refused (robot state only).
  GatewayBackend(const GatewayConfig& config, Participant& participant, RsiServer& rsi, FrameSource* camera);
  ~GatewayBackend() override;

  const char* kind() const override { return "gateway"; }
  std::string log_prefix() const override { return "vpf gateway"; }
  Conventions conventions() const override { return gateway_conventions(config_); }
  std::string conventions_owner() const override { return "this gateway (" + config_.source_file + ")"; }
  env::EpisodeStart begin(const env::EpisodeRequest& request) override;
  env::Readiness observe(const msg::StepKey& key, msg::Observation& out,
                         std::optional<msg::PathState>& path_state) override;
  void start_step(const msg::Action& action) override;
  std::optional<env::StepReport> finish_step() override;
  void end(msg::EndReason reason) override;
  env::EpisodeMeasures measures() const override { return measures_; }
  std::string failure() const override { return failure_; }

  BackendCounters counters() const {
    BackendCounters c = counters_;
    c.robot_states = robot_states_.load();
    return c;
  }
  void stop_robot_state();  // joins the state thread (before the writers are flushed)
  bool flush(std::chrono::milliseconds timeout);

 private:
  enum class Phase { kIdle, kApproach, kAwaitFrame, kMoving };
  struct StartPose {
    Eigen::Vector2d position_m;  // workbench
    double yaw_rad;              // of image up, workbench frame
  };

  static StartPose start_pose(const task::Path& path, const std::string& heading);
  bool settled(const CycleSnapshot& s) const;  // the last command applied and come to rest
  env::Readiness continue_approach();
  void start_scoring();
  // The turn of a step about z, radians (env.heading; see the .cc).
  double turn_for(const Eigen::Vector2d& step_workbench_m, double dyaw_rad, double camera_yaw_rad) const;
  env::StepReport score_step(const CycleSnapshot& pose);
  bool camera_stopped();  // no new frame for camera.frame_timeout_s
  void publish_robot_state();
  void state_loop();
  msg::TcpPose tcp_message(const CycleSnapshot& s) const;
  msg::PathState path_state_message(const msg::TcpPose& tcp) const;
  Eigen::Vector2d to_workbench_m(const CartesianPose& p) const;
  double yaw_rad(const CycleSnapshot& s) const;  // of image up

  GatewayConfig config_;
  RsiServer& rsi_;
  FrameSource* camera_;
  Writer<msg::RobotState> robot_state_writer_;

  Phase phase_ = Phase::kIdle;
  std::string path_spec_;  // env.path, then the last reset's
  bool has_path_ = false;  // then tracker_ scores each step
  task::Path path_;        // in travel order
  task::EpisodeTracker tracker_;
  std::uint32_t max_steps_ = 0, steps_ = 0;
  StartPose approach_{};
  std::string failure_;
  std::uint64_t command_id_ = 0;
  std::uint64_t watchdog_stops_seen_ = 0;  // to warn when a step is cut short
  double step_energy_start_j_ = 0, episode_energy_start_j_ = 0;
  std::int64_t phase_start_ns_ = 0, settled_ns_ = 0, episode_start_ns_ = 0;
  std::int64_t frame_after_ns_ = 0;  // the next observation's frame must be grabbed after this
  env::EpisodeMeasures measures_;
  BackendCounters counters_;

  std::uint64_t last_state_cycle_ = 0;       // state thread only
  std::atomic<std::uint64_t> state_key_{0};  // episode << 32 | step, for robot_state
  std::atomic<double> state_energy_start_j_{0};
  std::atomic<std::uint64_t> robot_states_{0};
  std::atomic<bool> stop_state_{false};
  std::thread state_thread_;
};

}  // namespace vpf::gateway
