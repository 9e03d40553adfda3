#include "robot_gateway/gateway/gateway_backend.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "pipeline/clock.h"
#include "pipeline/errors.h"
#include "task/camera_frame.h"
#include "task/path/path_geometry.h"
#include "task/path_spec.h"

namespace vpf::gateway {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr std::uint32_t kStepsWithoutPath = 1000;  // the step limit with no path to finish
// The approach to a path's start: sub-moves the motion watchdog (limits.watchdog_s, 0.5 s)
// lets finish at the default limits (20 mm at 0.25 m/s; 20 deg at 90 deg/s), and how close
// to the start pose counts as there.
constexpr double kApproachStep_m = 0.02;
constexpr double kApproachTurn_deg = 20;
constexpr double kApproachTolerance_m = 0.001;
constexpr double kApproachTurnTolerance_rad = 0.5 * M_PI / 180;

double seconds_since(std::int64_t start_ns) { return (steady_clock_ns() - start_ns) * 1e-9; }

}  // namespace

Conventions gateway_conventions(const GatewayConfig& config) {
  Conventions c;
  c.heading = config.env.heading;
  c.camera_footprint_m = config.camera.footprint_mm * 1e-3;
  c.image_width_px = c.image_height_px = kImageSidePx;
  // settle: a step lasts until the TCP has settled (0); stream: a fixed control step.
  c.control_step_s = config.env.motion == "stream" ? config.env.control_step_s : 0;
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

GatewayBackend::GatewayBackend(const GatewayConfig& config, Participant& participant, RsiServer& rsi,
                               FrameSource* camera)
    : config_(config), rsi_(rsi), camera_(camera), robot_state_writer_(participant), path_spec_(config.env.path) {
  state_thread_ = std::thread([this] { state_loop(); });
}

GatewayBackend::~GatewayBackend() { stop_robot_state(); }

env::EpisodeStart GatewayBackend::begin(const env::EpisodeRequest& request) {
  if (camera_ == nullptr) throw InputError("no camera configured (camera.source: none), so no observations");
  const std::string spec = request.path.empty() ? path_spec_ : request.path;
  task::Path path;
  if (!spec.empty()) path = load_gateway_path(spec, request.direction);  // throws InputError
  path_spec_ = spec;
  has_path_ = !spec.empty();
  max_steps_ = gateway_max_steps(config_, request.max_steps, has_path_ ? &path : nullptr);
  path_ = std::move(path);
  steps_ = 0;
  CycleSnapshot s;
  rsi_.snapshot(s);
  episode_energy_start_j_ = s.energy_j;
  episode_start_ns_ = steady_clock_ns();
  // The real robot cannot jump: with env.move_to_start it drives to the path's start first
  // (as vpf sim places its TCP there), otherwise the episode starts where the TCP is.
  if (has_path_ && config_.env.move_to_start) {
    approach_ = start_pose(path_, config_.env.heading);
    phase_start_ns_ = steady_clock_ns();
    phase_ = Phase::kApproach;
  } else {
    start_scoring();
  }
  return {spec, request.direction};
}

// Where vpf sim starts an episode on this path: the first waypoint (in travel order), facing
// along the first segment when the camera turns (follow, action), else the sim's fixed view
// (image up = workbench +y).
GatewayBackend::StartPose GatewayBackend::start_pose(const task::Path& path, const std::string& heading) {
  const Eigen::Vector2d first = path.waypoints_m.front(), d = path.waypoints_m[1] - first;
  return {first, heading == "fixed" ? M_PI / 2 : std::atan2(d.y(), d.x())};
}

// One sub-move at a time (each short enough for the motion watchdog), each waited for until
// it has settled, until the TCP stands at the start pose. kReady once it does.
env::Readiness GatewayBackend::continue_approach() {
  const bool timed_out = seconds_since(phase_start_ns_) > config_.env.approach_timeout_s;
  CycleSnapshot s;
  const bool moving = rsi_.snapshot(s) == 0 || (command_id_ != 0 && !settled(s));
  const Eigen::Vector2d to_go_m = approach_.position_m - to_workbench_m(s.actual);
  const double turn_rad = std::remainder(approach_.yaw_rad - yaw_rad(s), 2 * M_PI);
  if (!moving && to_go_m.norm() <= kApproachTolerance_m && std::fabs(turn_rad) <= kApproachTurnTolerance_rad) {
    start_scoring();
    return env::Readiness::kReady;
  }
  if (timed_out) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "the TCP did not reach the path's start within env.approach_timeout_s = %g s (workspace box, "
                  "A range?): braking",
                  config_.env.approach_timeout_s);
    failure_ = text;
    return env::Readiness::kFailed;
  }
  if (moving) {
    std::this_thread::sleep_for(std::chrono::microseconds(500));
    return env::Readiness::kNotYet;
  }
  const Eigen::Vector2d move_m = to_go_m.norm() > kApproachStep_m ? to_go_m.normalized() * kApproachStep_m : to_go_m;
  const double turn_deg = std::clamp(turn_rad / kDegToRad, -kApproachTurn_deg, kApproachTurn_deg);
  rsi_.command({.dx_m = move_m.x(), .dy_m = move_m.y(), .da_deg = turn_deg, .id = ++command_id_});
  return env::Readiness::kNotYet;
}

// The episode proper begins here: its energy, time and path progress count from this pose.
void GatewayBackend::start_scoring() {
  CycleSnapshot s;
  rsi_.snapshot(s);
  episode_energy_start_j_ = step_energy_start_j_ = s.energy_j;
  state_energy_start_j_ = s.energy_j;
  if (has_path_) tracker_.begin(path_, gateway_episode_rules(config_, max_steps_), to_workbench_m(s.actual));
  episode_start_ns_ = settled_ns_ = frame_after_ns_ = steady_clock_ns();
  phase_ = Phase::kAwaitFrame;
}

// Settled: the commands have arrived and so has the arm (RIst lags them by the servo and
// RSI's correction delay; a frame grabbed before would show it still moving).
bool GatewayBackend::settled(const CycleSnapshot& s) const {
  const EnvConfig& e = config_.env;
  return s.applied_command_id == command_id_ &&
         gateway::settled(s.move, {e.settle_speed_m_s, e.settle_distance_m, e.settle_turn_deg});
}

// The next observation must show the robot after the step: settle, a frame grabbed after it
// settled; stream, the latest frame grabbed while the step moved the arm (waiting for one after
// the step's end would make every step longer than env.control_step_s by the frame wait, and
// the arm run ahead of what vpf sim's kr6-rsi-stream predicts).
env::Readiness GatewayBackend::observe(const msg::StepKey& key, msg::Observation& out,
                                       std::optional<msg::PathState>& path_state) {
  state_key_.store((static_cast<std::uint64_t>(key.episode()) << 32) | key.step(), std::memory_order_relaxed);
  if (phase_ == Phase::kApproach) {
    const env::Readiness r = continue_approach();
    if (r != env::Readiness::kReady) return r;
  }
  CameraFrame frame;
  if (!camera_->latest(frame) || frame.grab_ns <= frame_after_ns_ || !frame.has_pose) {
    if (camera_stopped()) return env::Readiness::kFailed;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return env::Readiness::kNotYet;
  }
  out.stamp_ns(frame.grab_ns - episode_start_ns_);
  out.tcp(frame.pose_is_workbench ? frame.workbench_tcp : tcp_message(frame.pose));
  std::memcpy(out.pixels().data(), frame.rgb.data(), kImageBytes);
  if (has_path_) {  // at the pose the frame was grabbed with
    path_state = path_state_message(out.tcp());
    path_state->stamp_ns(out.stamp_ns());
  }
  return env::Readiness::kReady;
}

// The arm is at rest here (the step settled), so braking only holds it; the episode ends so
// that the driver hears of it instead of waiting for an observation that will not come.
bool GatewayBackend::camera_stopped() {
  const double waited_s = seconds_since(settled_ns_);
  if (waited_s < config_.camera.frame_timeout_s) return false;
  ++counters_.camera_stops;
  char text[300];
  std::snprintf(text, sizeof text,
                "no camera frame newer than the last step from %s for %.2f s (camera.frame_timeout_s): braking",
                camera_->description().c_str(), waited_s);
  failure_ = text;
  return true;
}

msg::PathState GatewayBackend::path_state_message(const msg::TcpPose& tcp) const {
  const task::PathRelativePose rel =
      task::relative_to_path(tracker_.path_index(), {tcp.x_m(), tcp.y_m()}, tcp.yaw_rad(), tracker_.arc_length_m(),
                             tracker_.progress_window_m());
  msg::PathState state;
  state.lateral_offset_m(rel.lateral_offset_m);
  state.heading_error_rad(rel.heading_error_rad);
  state.to_go_m(rel.to_go_m);
  state.progress(rel.progress);
  return state;
}

void GatewayBackend::start_step(const msg::Action& a) {
  state_key_.store((static_cast<std::uint64_t>(a.key().episode()) << 32) | a.key().step(), std::memory_order_relaxed);
  if (a.dyaw_rad() != 0 && config_.env.heading != "action" && counters_.ignored_turns++ == 0)
    std::fprintf(stderr, "vpf gateway: env.heading is %s: the action's dyaw_rad is ignored\n",
                 config_.env.heading.c_str());
  CycleSnapshot s;
  rsi_.snapshot(s);
  const double camera_yaw_rad = yaw_rad(s);
  Eigen::Vector2d step_m(a.dx_m(), a.dy_m());
  if (a.frame() == msg::FRAME_CAMERA)
    step_m = step_m.x() * task::image_right(camera_yaw_rad) + step_m.y() * task::image_up(camera_yaw_rad);
  const double turn_deg = turn_for(step_m, a.dyaw_rad(), camera_yaw_rad) / kDegToRad;
  rsi_.command({.dx_m = step_m.x(), .dy_m = step_m.y(), .da_deg = turn_deg, .id = ++command_id_});
  phase_start_ns_ = steady_clock_ns();
  phase_ = Phase::kMoving;
}

// The turn of this step (radians), as vpf sim's TCP motion turns the camera (tcp_motion.cc):
// follow faces the step's direction (the image's up along it), action takes the policy's
// dyaw; both at most env.max_turn_per_step_deg. The limiter then adds rate and range limits.
double GatewayBackend::turn_for(const Eigen::Vector2d& step_workbench_m, double dyaw_rad, double camera_yaw_rad) const {
  const double max_rad = config_.env.max_turn_per_step_deg * kDegToRad;
  double turn_rad = 0;
  if (config_.env.heading == "follow" && step_workbench_m.norm() > 1e-6)
    turn_rad = std::remainder(std::atan2(step_workbench_m.y(), step_workbench_m.x()) - camera_yaw_rad, 2 * M_PI);
  else if (config_.env.heading == "action")
    turn_rad = dyaw_rad;
  return std::clamp(turn_rad, -max_rad, max_rad);
}

std::optional<env::StepReport> GatewayBackend::finish_step() {
  CycleSnapshot s;
  const bool have = rsi_.snapshot(s) != 0;
  const double elapsed_s = seconds_since(phase_start_ns_);
  const bool timed_out = elapsed_s > config_.env.step_timeout_s;
  // stream: the step is its control step, whatever the arm does; the next action chains on.
  const bool done = have && (config_.env.motion == "stream" ? elapsed_s >= config_.env.control_step_s : settled(s));
  if (!done && !timed_out) {
    std::this_thread::sleep_for(std::chrono::microseconds(500));
    return std::nullopt;
  }
  if (!done) ++counters_.step_timeouts;
  const std::uint64_t watchdog_stops = rsi_.counters().watchdog_stops.load(std::memory_order_relaxed);
  if (watchdog_stops != watchdog_stops_seen_) {
    const std::uint64_t key = state_key_.load(std::memory_order_relaxed);
    std::fprintf(stderr,
                 "vpf gateway: warning: episode %u step %u was cut short by the watchdog: its move needs longer than "
                 "limits.watchdog_s = %g s\n",
                 static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key), config_.limits.watchdog_s);
    watchdog_stops_seen_ = watchdog_stops;
  }
  const env::StepReport report = score_step(s);
  settled_ns_ = steady_clock_ns();
  frame_after_ns_ = config_.env.motion == "stream" ? phase_start_ns_ : settled_ns_;
  phase_ = Phase::kAwaitFrame;
  return report;
}

// With a path, the simulation's own rules score the step (task/episode_tracker.h).
env::StepReport GatewayBackend::score_step(const CycleSnapshot& pose) {
  env::StepReport report;
  report.outcome.distance_m = std::nan("");
  if (has_path_)
    report.outcome = tracker_.on_step(to_workbench_m(pose.actual), seconds_since(phase_start_ns_),
                                      pose.energy_j - step_energy_start_j_);
  else if (steps_ + 1 >= max_steps_)
    report.outcome.reason = msg::END_STEP_LIMIT;
  step_energy_start_j_ = pose.energy_j;
  report.tcp = tcp_message(pose);
  report.stamp_ns = steady_clock_ns() - episode_start_ns_;  // time since the episode began, as the IDL says
  ++steps_;
  return report;
}

void GatewayBackend::end(msg::EndReason reason) {
  rsi_.command({.id = ++command_id_});  // a zero step and turn: brake to rest where the TCP is
  CycleSnapshot s;
  rsi_.snapshot(s);
  measures_ = {s.energy_j - episode_energy_start_j_, seconds_since(episode_start_ns_)};
  phase_ = Phase::kIdle;
}

Eigen::Vector2d GatewayBackend::to_workbench_m(const CartesianPose& p) const {
  return {(p.x_mm - config_.env.workbench_origin_mm[0]) * 1e-3, (p.y_mm - config_.env.workbench_origin_mm[1]) * 1e-3};
}

double GatewayBackend::yaw_rad(const CycleSnapshot& s) const {
  return (s.actual.a_deg + config_.camera.yaw_offset_deg) * kDegToRad;
}

msg::TcpPose GatewayBackend::tcp_message(const CycleSnapshot& s) const {
  const Eigen::Vector2d xy = to_workbench_m(s.actual);
  msg::TcpPose t;
  t.x_m(xy.x());
  t.y_m(xy.y());
  t.z_m(s.actual.z_mm * 1e-3);
  t.yaw_rad(yaw_rad(s));
  return t;
}

void GatewayBackend::state_loop() {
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

void GatewayBackend::publish_robot_state() {
  CycleSnapshot s;
  if (rsi_.snapshot(s) == 0 || s.cycle < last_state_cycle_ + config_.state_every_cycles) return;
  last_state_cycle_ = s.cycle;
  msg::RobotState m;
  const std::uint64_t key = state_key_.load(std::memory_order_relaxed);
  msg::StepKey k;
  k.env_id(config_.env.env_id);
  k.episode(static_cast<std::uint32_t>(key >> 32));
  k.step(static_cast<std::uint32_t>(key));
  m.key(k);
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

void GatewayBackend::stop_robot_state() {
  stop_state_ = true;
  if (state_thread_.joinable()) state_thread_.join();
}

bool GatewayBackend::flush(std::chrono::milliseconds timeout) {
  stop_robot_state();
  return robot_state_writer_.wait_acknowledged(timeout);
}

}  // namespace vpf::gateway
