#include "sim_publisher/env/sim_world.h"

#include <cmath>
#include <optional>
#include <stdexcept>

#include <opencv2/core.hpp>

#include "pipeline/errors.h"
#include "sim_publisher/camera/tcp_camera.h"
#include "sim_publisher/camera/workbench.h"
#include "sim_publisher/camera/workbench_randomisation.h"
#include "sim_publisher/env/blur_camera.h"
#include "sim_publisher/env/cell_motion.h"
#include "sim_publisher/robot/kinematics.h"
#include "task/path/builtin_paths.h"
#include "task/path/generated_paths.h"
#include "task/path/path_io.h"
#include "task/path/path_smoothing.h"
#include "task/path_spec.h"

namespace vpf::sim {
namespace {

constexpr double kPaperYaw_rad = M_PI / 2;  // image up = workbench +y: the paper's fixed view

double heading_of_first_segment(const task::Path& path) {
  const Eigen::Vector2d d = path.waypoints_m[1] - path.waypoints_m[0];
  return std::atan2(d.y(), d.x());
}

}  // namespace

task::PathOptions path_options(const SimConfig& config, const SimWorld* world) {
  task::PathOptions options;
  options.resample_spacing_m = config.resample_spacing_m;
  options.smoothing_weight = config.smoothing_weight;
  // Reach is checked with the paper's camera orientation; other yaws only turn the wrist.
  if (world)
    options.limits.reachable = [world](const Eigen::Vector2d& p) { return world->reachable(p, kPaperYaw_rad); };
  options.context = "for robot " + config.robot;
  return options;
}

task::EpisodeRules sim_episode_rules(const SimConfig& config, const task::Path& path, uint32_t max_steps) {
  task::EpisodeRules rules;
  rules.off_track_m = config.off_track_m;
  rules.max_steps =
      max_steps ? max_steps : effective_max_steps(config, task::path_length_m(path), path.waypoints_m.size());
  rules.completion_tolerance_m = config.completion_tolerance_m;
  return rules;
}

SimWorld::SimWorld(const SimConfig& config)
    : config_(config),
      model_(load_robot_model(config.urdf_file.empty() ? robot_urdf_path(config.robot) : config.urdf_file)),
      placement_(default_placement(config.robot)),
      bullet_(std::make_unique<BulletRobot>(model_, placement_,
                                            PhysicsConfig{config.control_step_s, config.physics_substeps})),
      q_command_(placement_.home_q),
      noise_rng_(static_cast<std::mt19937::result_type>(config.seed)),
      realistic_(!config.realism.is_ideal()) {
  // One simulation is one core: parallel rollouts come from several sims (--env-id).
  cv::setNumThreads(1);
  // Load (and so validate) the configured path now: bad input fails before any DDS wait.
  loaded_path_spec_ = task::resolved_path_spec(config_.path, config_.seed);
  path_file_order_ = load_path(loaded_path_spec_);
}

SimWorld::~SimWorld() = default;

bool SimWorld::reachable(const Eigen::Vector2d& point_m, double yaw_rad) const {
  return vpf::sim::reachable(model_, placement_, point_m.x(), point_m.y(), yaw_rad,
                             ik_seed_for(model_, placement_, point_m.x(), point_m.y(), yaw_rad));
}

task::Path SimWorld::load_path(const std::string& spec) const {
  return task::load_task_path(spec, path_options(config_, this));
}

void SimWorld::rebuild_workbench(uint64_t seed) {
  if (config_.workbench_image) {
    if (texture_) return;  // a photo does not change between episodes
    const WorkbenchImage& image = *config_.workbench_image;
    texture_ = std::make_unique<WorkbenchTexture>(load_workbench_image(
        image.file, image.pixels_per_m, Eigen::Vector2d(image.origin_col_px, image.origin_row_px)));
  } else if (config_.randomisation.enabled) {
    std::mt19937 rng(static_cast<std::mt19937::result_type>(seed));
    texture_ = std::make_unique<WorkbenchTexture>(
        randomised_workbench(path_file_order_, config_.workbench, config_.randomisation, rng));
  } else {
    texture_ = std::make_unique<WorkbenchTexture>(draw_workbench(path_file_order_, config_.workbench));
  }
  if (realistic_)
    blur_camera_ = std::make_unique<BlurCamera>(*texture_, with_scale_error(config_.camera, config_.realism));
  else
    camera_ = std::make_unique<TcpCamera>(*texture_, config_.camera);
}

void SimWorld::begin_episode(const std::string& requested_spec, int direction, uint64_t seed, uint32_t max_steps) {
  const std::string path_spec = task::resolved_path_spec(requested_spec, seed);  // "generated": this episode's draw
  const bool new_path = path_spec != loaded_path_spec_ || !has_camera();
  if (path_spec != loaded_path_spec_) {
    path_file_order_ = load_path(path_spec);
    loaded_path_spec_ = path_spec;
  }
  direction_ = direction < 0 ? -1 : +1;
  path_ = direction_ > 0 ? path_file_order_ : task::reversed(path_file_order_);
  if (new_path || config_.randomisation.enabled || !has_camera()) {
    if (new_path && !config_.workbench_image) texture_.reset();
    rebuild_workbench(seed);
  }
  noise_rng_.seed(static_cast<std::mt19937::result_type>(seed));

  const double yaw = config_.heading == HeadingMode::fixed ? kPaperYaw_rad : heading_of_first_segment(path_);
  commanded_tcp_ = jittered_start({path_.waypoints_m.front().x(), path_.waypoints_m.front().y(), yaw},
                                  heading_of_first_segment(path_), config_.start_jitter, seed);
  const Eigen::Vector2d start = commanded_tcp_.position_m();
  move_robot_to(commanded_tcp_);
  next_waypoint_ = 1;
  if (realistic_) begin_realism(seed);

  tracker_.begin(path_, sim_episode_rules(config_, path_, max_steps), start);
}

void SimWorld::move_robot_to(const PlanarPose& pose) {
  const IkResult ik = solve_tool_down(model_, placement_, pose.x_m, pose.y_m, pose.yaw_rad,
                                      ik_seed_for(model_, placement_, pose.x_m, pose.y_m, pose.yaw_rad));
  if (!ik.converged)
    throw InputError("robot " + model_.name + " cannot reach the path start (" + std::to_string(pose.x_m) + ", " +
                     std::to_string(pose.y_m) + ") m");
  q_command_ = ik.q;
  bullet_->reset(q_command_);
  axes_ = AxisState{q_command_, JointVector::Zero(), JointVector::Zero(), JointVector::Zero()};
  measured_tcp_ = pose;
}

void SimWorld::observe(uint8_t* rgb_out) {
  if (realistic_) return observe_realistic(PlanarPose{}, rgb_out);
  camera_->render(measured_tcp_.x_m, measured_tcp_.y_m, measured_tcp_.yaw_rad, rgb_out,
                  config_.camera.noise_sd > 0 ? &noise_rng_ : nullptr);
}

task::StepOutcome SimWorld::apply(const Eigen::Vector2d& step_m, bool camera_frame, double dyaw_rad) {
  if (realistic_) return apply_realistic(step_m, camera_frame, dyaw_rad);
  const Eigen::Vector2d step_workbench =
      camera_frame ? task::camera_to_workbench(step_m, commanded_tcp_.yaw_rad) : step_m;
  const PlanarPose wanted = advance(commanded_tcp_, step_workbench, dyaw_rad, config_.heading, motion_limits(config_));
  const IkResult ik = solve_tool_down(model_, placement_, wanted.x_m, wanted.y_m, wanted.yaw_rad, q_command_);
  // Out of reach: the robot stays at its last reachable set-point (the episode rules
  // then end it off track or at the step limit).
  if (ik.converged) {
    commanded_tcp_ = wanted;
    q_command_ = ik.q;
  }
  bullet_->step(q_command_);
  read_joints(commanded_tcp_.yaw_rad);
  if (next_waypoint_ < path_.waypoints_m.size()) ++next_waypoint_;
  return tracker_.on_step(measured_tcp_.position_m(), config_.control_step_s,
                          axes_.power_w.sum() * config_.control_step_s);
}

void SimWorld::read_joints(double yaw_reference_rad) {
  const JointState joints = bullet_->state();
  axes_.position_rad = joints.position_rad;
  axes_.velocity_rad_s = joints.velocity_rad_s;
  axes_.torque_nm = joints.torque_nm;
  axes_.power_w = joints.mechanical_power_w();
  const Eigen::Isometry3d tcp = tcp_in_workbench(model_, placement_, joints.position_rad);
  measured_tcp_ = {tcp.translation().x(), tcp.translation().y(),
                   nearest_equivalent_angle(tool_yaw_rad(tcp), yaw_reference_rad)};
}

void SimWorld::stop_episode() { tracker_.stop(); }

Eigen::Vector2d SimWorld::expert_step(bool camera_frame) const {
  const size_t target = std::min(next_waypoint_, path_.waypoints_m.size() - 1);
  const Eigen::Vector2d step = path_.waypoints_m[target] - commanded_tcp_.position_m();
  return camera_frame ? task::workbench_to_camera(step, commanded_tcp_.yaw_rad) : step;
}

PlanarPose SimWorld::perturbed_pose(double lateral_m, double dyaw_rad) const {
  const size_t next = std::min(next_waypoint_, path_.waypoints_m.size() - 1);
  Eigen::Vector2d tangent = path_.waypoints_m[next] - path_.waypoints_m[next - 1];
  tangent = tangent.norm() > 1e-12 ? tangent.normalized() : Eigen::Vector2d::UnitX();
  const Eigen::Vector2d normal(-tangent.y(), tangent.x());
  PlanarPose p = commanded_tcp_;
  p.x_m += normal.x() * lateral_m;
  p.y_m += normal.y() * lateral_m;
  p.yaw_rad += dyaw_rad;
  return p;
}

void SimWorld::observe_at(const PlanarPose& pose, uint8_t* rgb_out) {
  if (realistic_) {
    const PlanarPose shift{pose.x_m - commanded_tcp_.x_m, pose.y_m - commanded_tcp_.y_m,
                           pose.yaw_rad - commanded_tcp_.yaw_rad};
    return observe_realistic(shift, rgb_out);
  }
  camera_->render(pose.x_m, pose.y_m, pose.yaw_rad, rgb_out, config_.camera.noise_sd > 0 ? &noise_rng_ : nullptr);
}

Eigen::Vector2d SimWorld::expert_step_from(const PlanarPose& pose, bool camera_frame) const {
  const size_t target = std::min(next_waypoint_, path_.waypoints_m.size() - 1);
  const Eigen::Vector2d step = path_.waypoints_m[target] - pose.position_m();
  return camera_frame ? task::workbench_to_camera(step, pose.yaw_rad) : step;
}

double SimWorld::corrective_gain() const {
  return config_.corrective_gain > 0 ? config_.corrective_gain
                                     : corrective_gain_for(config_.realism, config_.control_step_s);
}

Eigen::Vector2d SimWorld::corrective_step_from(const PlanarPose& pose, bool camera_frame) const {
  const double gain = corrective_gain();
  if (gain == 1.0) return expert_step_from(pose, camera_frame);
  const size_t target = std::min(next_waypoint_, path_.waypoints_m.size() - 1);
  const Eigen::Vector2d step = path_.waypoints_m[target] - commanded_tcp_.position_m() +
                               gain * (commanded_tcp_.position_m() - pose.position_m());
  return camera_frame ? task::workbench_to_camera(step, pose.yaw_rad) : step;
}

bool SimWorld::expert_done() const {
  return next_waypoint_ >= path_.waypoints_m.size() && (!realistic_ || tracker_.ended());
}

double SimWorld::tcp_height_m() const { return placement_.tool_height_m; }

double SimWorld::step_start_s() const {
  if (realistic_ && cell_) return cell_->time_s();
  return static_cast<double>(tracker_.steps()) * config_.control_step_s;
}

int64_t SimWorld::sim_time_ns() const {
  if (realistic_ && cell_) return std::llround(cell_->time_s() * 1e9);
  return static_cast<int64_t>(tracker_.steps()) * std::llround(config_.control_step_s * 1e9);
}

}  // namespace vpf::sim
