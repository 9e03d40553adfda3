#include "robot_gateway/gateway/gateway_node.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "pipeline/clock.h"
#include "pipeline/conventions.h"
#include "task/path/path_geometry.h"
#include "task/path_spec.h"
#include "task/camera_frame.h"

namespace vpf::gateway {
namespace {

constexpr auto kActionWait = std::chrono::milliseconds(2);
constexpr double kDegToRad = M_PI / 180.0;
constexpr std::uint32_t kStepsWithoutPath = 1000;  // the step limit with no path to finish
// The approach to a path's start: sub-moves the motion watchdog (limits.watchdog_s, 0.5 s)
// lets finish at the default limits (20 mm at 0.25 m/s; 20 deg at 90 deg/s), and how close
// to the start pose counts as there.
constexpr double kApproachStep_m = 0.02;
constexpr double kApproachTurn_deg = 20;
constexpr double kApproachTolerance_m = 0.001;
constexpr double kApproachTurnTolerance_rad = 0.5 * M_PI / 180;

msg::StepKey key_of(std::uint32_t env, std::uint32_t episode, std::uint32_t step) {
  msg::StepKey k;
  k.env_id(env);
  k.episode(episode);
  k.step(step);
  return k;
}

const char* end_reason_name(msg::EndReason reason) {
  switch (reason) {
    case msg::END_PATH_COMPLETE: return "path complete";
    case msg::END_OFF_TRACK: return "off track";
    case msg::END_STEP_LIMIT: return "step limit";
    default: return "stopped";
  }
}

}  // namespace

GatewayNode::GatewayNode(const GatewayConfig& config, Participant& participant, RsiServer& rsi, FrameSource* camera)
    : config_(config),
      rsi_(rsi),
      camera_(camera),
      observation_writer_(participant),
      step_result_writer_(participant),
      path_state_writer_(participant),
      robot_state_writer_(participant),
      episode_writer_(participant),
      env_info_writer_(participant),
      actions_(participant),
      commands_(participant),
      observation_(std::make_unique<msg::Observation>()),
      path_spec_(config.env.path) {
  publish_env_info();
  state_thread_ = std::thread([this] { state_loop(); });
}

Conventions gateway_conventions(const GatewayConfig& config) {
  Conventions c;
  c.heading = config.env.heading;
  c.camera_footprint_m = config.camera.footprint_mm * 1e-3;
  c.image_width_px = c.image_height_px = kImageSidePx;
  c.control_step_s = 0;  // a step lasts until the TCP has settled
  c.max_turn_per_step_rad = config.env.max_turn_per_step_deg * kDegToRad;
  c.robot = config.env.robot;
  return c;
}

task::EpisodeRules gateway_episode_rules(const GatewayConfig& config, std::uint32_t max_steps) {
  task::EpisodeRules rules;
  rules.off_track_m = config.env.off_track_m;
  rules.max_steps = max_steps;
  return rules;
}

std::uint32_t gateway_max_steps(const GatewayConfig& config, std::uint32_t reset_max_steps, const task::Path* path) {
  if (reset_max_steps != 0) return reset_max_steps;
  if (config.env.max_steps != 0) return config.env.max_steps;
  return path ? task::default_max_steps(task::path_length_m(*path), path->waypoints_m.size()) : kStepsWithoutPath;
}

task::Path load_gateway_path(const std::string& spec, int direction) {
  return task::in_direction(task::load_task_path(task::resolved_path_spec(spec, 0), task::PathOptions{}), direction);
}

void GatewayNode::publish_env_info() {
  msg::EnvInfo info;
  info.env_id(config_.env.env_id);
  info.kind("gateway");
  fill_env_info(gateway_conventions(config_), info);
  info.refused(refused_);
  env_info_writer_.write(info);
}

void GatewayNode::refuse_reset(const std::string& why) {
  ++counters_.refused_resets;  // a bad reset must not end the gateway
  std::fprintf(stderr, "vpf gateway: reset refused: %s\n", why.c_str());
  refused_ = why;
  publish_env_info();
}

GatewayNode::~GatewayNode() {
  stop_state_ = true;
  if (state_thread_.joinable()) state_thread_.join();
}

void GatewayNode::state_loop() {
  bool warned = false;
  while (!stop_state_) {
    try {
      publish_robot_state();
    } catch (const std::exception& e) {  // a reader that stopped taking: keep the gateway alive
      if (!warned) std::fprintf(stderr, "vpf gateway: warning: vpf/robot_state: %s\n", e.what());
      warned = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

bool GatewayNode::for_me(std::uint32_t env_id) const {
  return env_id == config_.env.env_id || env_id == msg::ALL_ENVS;
}

void GatewayNode::poll() {
  handle_commands(phase_ == Phase::kIdle ? kActionWait : std::chrono::milliseconds(0));
  // Actions are taken in every phase (those not awaited are dropped): every env reads every
  // env's actions, and a reader that stops taking fills up and blocks the trainer's writer.
  if (phase_ != Phase::kAwaitAction) handle_actions(std::chrono::nanoseconds(0));
  switch (phase_) {
    case Phase::kAwaitAction: handle_actions(kActionWait); break;
    case Phase::kMoving: check_motion(); break;
    case Phase::kApproach: continue_approach(); break;
    case Phase::kAwaitFrame:
      if (!publish_observation()) {
        check_camera_alive();
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
      break;
    case Phase::kIdle: break;
  }
  state_key_.store((static_cast<std::uint64_t>(episode_) << 32) | step_, std::memory_order_relaxed);
}

void GatewayNode::handle_commands(std::chrono::nanoseconds timeout) {
  commands_.take_each(
      [&](const Sample<msg::EnvCommand>& s) {
        if (!for_me(s.data.env_id())) return;
        if (s.data.kind() == msg::COMMAND_CLOSE) {
          closed_ = true;
          return;
        }
        if (phase_ != Phase::kIdle) end_episode(msg::END_STOPPED);
        begin_episode(s.data);
      },
      timeout);
}

void GatewayNode::begin_episode(const msg::EnvCommand& reset) {
  if (camera_ == nullptr) return refuse_reset("no camera configured (camera.source: none), so no observations");
  const std::string spec = reset.path().empty() ? path_spec_ : reset.path();
  task::Path path;
  try {
    if (!reset.policy_conventions().empty()) {
      const Conventions policy = conventions_from_text(reset.policy_conventions(), "vpf/env_command");
      const std::string mismatch = convention_mismatch(policy, gateway_conventions(config_));
      if (!mismatch.empty())
        return refuse_reset("the policy's conventions differ from this gateway's (" + config_.source_file + "): " +
                            mismatch);
    }
    if (!spec.empty()) path = load_gateway_path(spec, reset.direction() < 0 ? -1 : +1);
  } catch (const std::exception& e) {
    return refuse_reset(e.what());
  }
  if (!refused_.empty()) {  // an accepted reset clears the last refusal
    refused_.clear();
    publish_env_info();
  }
  path_spec_ = spec;
  reset_ = reset;
  episode_ = next_episode_++;
  step_ = 0;
  max_steps_ = gateway_max_steps(config_, reset.max_steps(), spec.empty() ? nullptr : &path);
  total_reward_ = distance_sum_m_ = 0;
  has_path_ = !spec.empty();
  path_ = std::move(path);
  ++counters_.episodes;
  episode_start_ns_ = steady_clock_ns();
  episode_writer_.write(episode_message(msg::EPISODE_BEGIN));
  // The real robot cannot jump: with env.move_to_start it drives to the path's start first
  // (as vpf sim places its TCP there), otherwise the episode starts where the TCP is.
  if (has_path_ && config_.env.move_to_start) {
    approach_ = start_pose(path_, config_.env.heading);
    approach_start_ns_ = steady_clock_ns();
    phase_ = Phase::kApproach;
    continue_approach();
    return;
  }
  start_scoring();
}

// Where vpf sim starts an episode on this path: the first waypoint (in travel order), facing
// along the first segment when the camera turns (follow, action), else the sim's fixed view
// (image up = workbench +y).
GatewayNode::StartPose GatewayNode::start_pose(const task::Path& path, const std::string& heading) {
  const Eigen::Vector2d first = path.waypoints_m.front(), d = path.waypoints_m[1] - first;
  return {first, heading == "fixed" ? M_PI / 2 : std::atan2(d.y(), d.x())};
}

// One sub-move at a time (each short enough for the motion watchdog), each waited for until
// it has settled, until the TCP stands at the start pose.
void GatewayNode::continue_approach() {
  CycleSnapshot s;
  if (rsi_.snapshot(s) == 0 || (command_id_ != 0 && !settled(s))) {
    std::this_thread::sleep_for(std::chrono::microseconds(500));
    if ((steady_clock_ns() - approach_start_ns_) * 1e-9 > config_.env.approach_timeout_s) fail_approach();
    return;
  }
  const Eigen::Vector2d to_go_m = approach_.position_m - to_workbench_m(s.actual);
  const double yaw_rad = (s.actual.a_deg + config_.camera.yaw_offset_deg) * kDegToRad;
  const double turn_rad = std::remainder(approach_.yaw_rad - yaw_rad, 2 * M_PI);
  if (to_go_m.norm() <= kApproachTolerance_m && std::fabs(turn_rad) <= kApproachTurnTolerance_rad) {
    start_scoring();
    return;
  }
  if ((steady_clock_ns() - approach_start_ns_) * 1e-9 > config_.env.approach_timeout_s) return fail_approach();
  const Eigen::Vector2d move_m = to_go_m.norm() > kApproachStep_m ? to_go_m.normalized() * kApproachStep_m : to_go_m;
  const double turn_deg = std::clamp(turn_rad / kDegToRad, -kApproachTurn_deg, kApproachTurn_deg);
  rsi_.command({.dx_m = move_m.x(), .dy_m = move_m.y(), .da_deg = turn_deg, .id = ++command_id_});
}

void GatewayNode::fail_approach() {
  std::fprintf(stderr,
               "vpf gateway: error: the TCP did not reach the path's start within env.approach_timeout_s = %g s "
               "(workspace box, A range?): braking, episode %u ends as stopped\n",
               config_.env.approach_timeout_s, episode_);
  end_episode(msg::END_STOPPED);
}

// The episode proper begins here: its energy, time and path progress count from this pose.
void GatewayNode::start_scoring() {
  CycleSnapshot s;
  rsi_.snapshot(s);
  episode_energy_start_j_ = step_energy_start_j_ = s.energy_j;
  state_energy_start_j_ = s.energy_j;
  if (has_path_) tracker_.begin(path_, gateway_episode_rules(config_, max_steps_), to_workbench_m(s.actual));
  episode_start_ns_ = settled_ns_ = steady_clock_ns();
  phase_ = Phase::kAwaitFrame;
}

bool GatewayNode::settled(const CycleSnapshot& s) const {
  return s.applied_command_id == command_id_ &&
         ((s.distance_to_goal_m <= config_.env.settle_distance_m && s.speed_m_s <= config_.env.settle_speed_m_s &&
           s.turn_to_goal_deg <= config_.env.settle_turn_deg) ||
          !s.has_target);
}

msg::Episode GatewayNode::episode_message(msg::EpisodeEvent event) const {
  msg::Episode e;
  e.env_id(config_.env.env_id);
  e.episode(episode_);
  e.event(event);
  e.mode(reset_.mode());
  e.path_name(path_spec_);
  e.direction(reset_.direction() < 0 ? -1 : +1);
  e.seed(reset_.seed());
  return e;
}

void GatewayNode::handle_actions(std::chrono::nanoseconds timeout) {
  actions_.take_each(
      [&](const Sample<msg::Action>& sample) {
        const msg::Action& a = sample.data;
        if (phase_ != Phase::kAwaitAction || !for_me(a.key().env_id())) return;
        if (a.key().episode() != episode_ || a.key().step() != step_) {
          ++counters_.stale_actions;  // an answer to an older observation
          return;
        }
        if (!std::isfinite(a.dx_m()) || !std::isfinite(a.dy_m()) || !std::isfinite(a.dyaw_rad())) {
          if (counters_.invalid_actions++ == 0)
            std::fprintf(stderr, "vpf gateway: ignoring an action with non-finite values (episode %u step %u)\n",
                         episode_, step_);
          return;
        }
        if (a.dyaw_rad() != 0 && config_.env.heading != "action" && counters_.ignored_turns++ == 0)
          std::fprintf(stderr, "vpf gateway: env.heading is %s: the action's dyaw_rad is ignored\n",
                       config_.env.heading.c_str());
        CycleSnapshot s;
        rsi_.snapshot(s);
        const double yaw_rad = (s.actual.a_deg + config_.camera.yaw_offset_deg) * kDegToRad;
        Eigen::Vector2d step_m(a.dx_m(), a.dy_m());
        if (a.frame() == msg::FRAME_CAMERA)
          step_m = step_m.x() * task::image_right(yaw_rad) + step_m.y() * task::image_up(yaw_rad);
        const double turn_deg = turn_for(step_m, a.dyaw_rad(), yaw_rad) / kDegToRad;
        rsi_.command({.dx_m = step_m.x(), .dy_m = step_m.y(), .da_deg = turn_deg, .id = ++command_id_});
        move_start_ns_ = steady_clock_ns();
        phase_ = Phase::kMoving;
      },
      timeout);
}

// The turn of this step (radians), as vpf sim's TCP motion turns the camera (tcp_motion.cc):
// follow faces the step's direction (the image's up along it), action takes the policy's
// dyaw; both at most env.max_turn_per_step_deg. The limiter then adds rate and range limits.
double GatewayNode::turn_for(const Eigen::Vector2d& step_workbench_m, double dyaw_rad, double camera_yaw_rad) const {
  const double max_rad = config_.env.max_turn_per_step_deg * kDegToRad;
  double turn_rad = 0;
  if (config_.env.heading == "follow" && step_workbench_m.norm() > 1e-6)
    turn_rad = std::remainder(std::atan2(step_workbench_m.y(), step_workbench_m.x()) - camera_yaw_rad, 2 * M_PI);
  else if (config_.env.heading == "action")
    turn_rad = dyaw_rad;
  return std::clamp(turn_rad, -max_rad, max_rad);
}

void GatewayNode::check_motion() {
  CycleSnapshot s;
  const bool have = rsi_.snapshot(s) != 0;
  const bool timed_out = (steady_clock_ns() - move_start_ns_) * 1e-9 > config_.env.step_timeout_s;
  const bool done = have && settled(s);
  if (!done && !timed_out) {
    std::this_thread::sleep_for(std::chrono::microseconds(500));
    return;
  }
  if (!done) ++counters_.step_timeouts;
  const std::uint64_t watchdog_stops = rsi_.counters().watchdog_stops.load(std::memory_order_relaxed);
  if (watchdog_stops != watchdog_stops_seen_) {
    std::fprintf(stderr,
                 "vpf gateway: warning: episode %u step %u was cut short by the watchdog: its move needs longer than "
                 "limits.watchdog_s = %g s\n",
                 episode_, step_, config_.limits.watchdog_s);
    watchdog_stops_seen_ = watchdog_stops;
  }
  finish_step(s);
}

Eigen::Vector2d GatewayNode::to_workbench_m(const CartesianPose& p) const {
  return {(p.x_mm - config_.env.workbench_origin_mm[0]) * 1e-3, (p.y_mm - config_.env.workbench_origin_mm[1]) * 1e-3};
}

void GatewayNode::finish_step(const CycleSnapshot& pose) {
  // With a path, the simulation's own rules score the step (task/episode_tracker.h).
  task::StepOutcome score;
  score.distance_m = std::nan("");
  if (has_path_)
    score = tracker_.on_step(to_workbench_m(pose.actual), (steady_clock_ns() - move_start_ns_) * 1e-9,
                             pose.energy_j - step_energy_start_j_);
  else if (step_ + 1 >= max_steps_)
    score.reason = msg::END_STEP_LIMIT;
  step_energy_start_j_ = pose.energy_j;
  msg::StepResult r;
  r.key(key_of(config_.env.env_id, episode_, step_));
  r.stamp_ns(steady_clock_ns() - episode_start_ns_);  // time since the episode began, as the IDL says
  r.reward(score.reward);
  r.distance_m(score.distance_m);
  r.progress(score.progress);
  r.tcp(tcp_message(pose));
  const msg::EndReason reason = score.reason;
  r.reason(reason);
  r.done(reason == msg::END_PATH_COMPLETE || reason == msg::END_OFF_TRACK);
  r.truncated(reason == msg::END_STEP_LIMIT);
  step_result_writer_.write(r);
  total_reward_ += score.reward;
  distance_sum_m_ += score.distance_m;
  ++counters_.steps;
  ++step_;
  if (reason != msg::END_NONE) {
    end_episode(reason);
    return;
  }
  settled_ns_ = steady_clock_ns();
  phase_ = Phase::kAwaitFrame;
  publish_observation();
}

// The next observation must show the robot after the step: a frame grabbed after it settled.
bool GatewayNode::publish_observation() {
  CameraFrame frame;
  if (!camera_->latest(frame) || frame.grab_ns <= settled_ns_ || !frame.has_pose) return false;
  observation_->key(key_of(config_.env.env_id, episode_, step_));
  observation_->stamp_ns(frame.grab_ns - episode_start_ns_);
  observation_->tcp(frame.pose_is_workbench ? frame.workbench_tcp : tcp_message(frame.pose));
  if (has_path_) publish_path_state(observation_->key(), observation_->stamp_ns(), observation_->tcp());
  std::memcpy(observation_->pixels().data(), frame.rgb.data(), kImageBytes);
  observation_writer_.write(*observation_);
  phase_ = Phase::kAwaitAction;
  return true;
}

// The arm is at rest here (the step settled), so braking only holds it; the episode ends so
// that the driver hears of it instead of waiting for an observation that will not come.
void GatewayNode::check_camera_alive() {
  const double waited_s = (steady_clock_ns() - settled_ns_) * 1e-9;
  if (waited_s < config_.camera.frame_timeout_s) return;
  ++counters_.camera_stops;
  std::fprintf(stderr,
               "vpf gateway: error: no camera frame newer than the last step from %s for %.2f s "
               "(camera.frame_timeout_s): braking, episode %u ends as stopped\n",
               camera_->description().c_str(), waited_s, episode_);
  end_episode(msg::END_STOPPED);
}

// Before the observation (as vpf sim does), at the pose the frame was grabbed with.
void GatewayNode::publish_path_state(const msg::StepKey& key, int64_t stamp_ns, const msg::TcpPose& tcp) {
  const task::PathRelativePose rel = task::relative_to_path(tracker_.path_index(), {tcp.x_m(), tcp.y_m()}, tcp.yaw_rad(),
                                                            tracker_.arc_length_m(), tracker_.progress_window_m());
  msg::PathState state;
  state.key(key);
  state.stamp_ns(stamp_ns);
  state.lateral_offset_m(rel.lateral_offset_m);
  state.heading_error_rad(rel.heading_error_rad);
  state.to_go_m(rel.to_go_m);
  state.progress(rel.progress);
  path_state_writer_.write(state);
}

msg::TcpPose GatewayNode::tcp_message(const CycleSnapshot& s) const {
  const Eigen::Vector2d xy = to_workbench_m(s.actual);
  msg::TcpPose t;
  t.x_m(xy.x());
  t.y_m(xy.y());
  t.z_m(s.actual.z_mm * 1e-3);
  t.yaw_rad(s.actual.a_deg * kDegToRad + config_.camera.yaw_offset_deg * kDegToRad);
  return t;
}

void GatewayNode::publish_robot_state() {
  CycleSnapshot s;
  if (rsi_.snapshot(s) == 0 || s.cycle < last_state_cycle_ + config_.state_every_cycles) return;
  last_state_cycle_ = s.cycle;
  msg::RobotState m;
  const std::uint64_t key = state_key_.load(std::memory_order_relaxed);
  m.key(key_of(config_.env.env_id, static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key)));
  m.stamp_ns(s.receive_ns);
  m.tcp(tcp_message(s));
  for (int i = 0; i < 6; ++i) {
    m.joint_position_rad()[i] = s.axis_deg[i] * kDegToRad;
    m.joint_velocity_rad_s()[i] = s.axis_velocity_deg_s[i] * kDegToRad;
    const double omega = std::fabs(s.axis_velocity_deg_s[i] * kDegToRad);
    m.axis_power_w()[i] = s.has_power ? s.axis_power_w[i] : 0.0;
    m.joint_torque_nm()[i] = (s.has_power && omega > 1e-9) ? s.axis_power_w[i] / omega : 0.0;
  }
  m.energy_j(s.energy_j - state_energy_start_j_.load());
  robot_state_writer_.write(m);
  robot_states_.fetch_add(1);
}

void GatewayNode::end_episode(msg::EndReason reason) {
  rsi_.command({.id = ++command_id_});  // a zero step and turn: brake to rest where the TCP is
  CycleSnapshot s;
  rsi_.snapshot(s);
  msg::Episode e = episode_message(msg::EPISODE_END);
  e.steps(step_);
  e.total_reward(total_reward_);
  e.mean_distance_m(step_ > 0 ? distance_sum_m_ / step_ : std::nan(""));
  e.energy_j(s.energy_j - episode_energy_start_j_);
  e.duration_s((steady_clock_ns() - episode_start_ns_) * 1e-9);
  e.reason(reason);
  episode_writer_.write(e);
  std::fprintf(stderr, "vpf gateway: episode %u ended (%s) after %u steps\n", episode_, end_reason_name(reason), step_);
  phase_ = Phase::kIdle;
}

void GatewayNode::end_episode_stopped() {
  if (phase_ != Phase::kIdle) end_episode(msg::END_STOPPED);
}

void GatewayNode::flush() {
  stop_state_ = true;
  if (state_thread_.joinable()) state_thread_.join();
  const auto t = std::chrono::seconds(3);
  observation_writer_.wait_acknowledged(t);
  step_result_writer_.wait_acknowledged(t);
  path_state_writer_.wait_acknowledged(t);
  robot_state_writer_.wait_acknowledged(t);
  episode_writer_.wait_acknowledged(t);
}

}  // namespace vpf::gateway
