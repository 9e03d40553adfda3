// SimWorld under a realism profile other than `ideal` (see sim_world.h and realism.h): the
// gateway's motion (cell_motion.h) in settle or stream mode, the delayed and blurred image,
// the camera mount and the lighting of the episode.
#include <algorithm>
#include <cmath>

#include "sim_publisher/env/blur_camera.h"
#include "sim_publisher/env/cell_motion.h"
#include "sim_publisher/env/sim_world.h"
#include "sim_publisher/robot/kinematics.h"

namespace vpf::sim {

int SimWorld::servo_cycles() const {
  return std::max(1, static_cast<int>(std::lround(config_.control_step_s / config_.realism.rsi_cycle_s)));
}

int SimWorld::cycles_for(double duration_s) const {
  return static_cast<int>(std::lround(duration_s / config_.realism.rsi_cycle_s));
}

bool SimWorld::settle_mode() const { return config_.realism.motion == gateway::MotionMode::kSettle; }

void SimWorld::begin_realism(uint64_t seed) {
  // The episode's cell (mount jitter, lighting, frame timing, a randomised cell) comes from
  // its seed alone, apart from the noise stream, so runs repeat per seed and differ across seeds.
  std::seed_seq cell_seed{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), 0x5EA1C311u};
  std::mt19937 rng(cell_seed);
  mount_ = draw_mount(config_.realism, rng);
  lighting_ = draw_lighting(config_.realism, config_.camera.brightness_gain, rng);
  frame_rng_.seed(rng());
  const bool randomised = config_.randomise_cell > 0;
  cell_profile_ = randomised ? randomised_cell(config_.realism, config_.randomise_cell, rng) : config_.realism;
  if (!cell_ || randomised) cell_ = std::make_unique<CellMotion>(cell_motion_params(cell_profile_));
  const RealismProfile& r = cell_profile_;
  cell_->reset(commanded_tcp_);
  cycles_since_bullet_ = 0;
  q_goal_ = q_command_;
  // Long enough for the oldest pose an image can show, with a step to spare.
  history_ = PoseHistory(r.delay_s + r.delay_jitter_s + r.exposure_s + 1.0 / r.camera_fps + 2 * config_.control_step_s);
  history_.reset(0.0, measured_tcp_);
  frame_ = FrameTiming{r.delay_s, 0, 0};  // the first image: as the profile says
}

// One RSI cycle of the cell; every control step's worth of cycles Bullet follows. Returns
// the energy of the joints Bullet moved (0 when it did not).
double SimWorld::run_cell_cycle() {
  cell_->cycle();
  history_.push(cell_->time_s(), cell_->measured());
  return ++cycles_since_bullet_ >= servo_cycles() ? move_bullet_to_cell() : 0.0;
}

// Bullet takes the joints to where the arm put the TCP since it last did (one IK).
double SimWorld::move_bullet_to_cell() {
  if (cycles_since_bullet_ == 0) return 0;
  const double moved_s = cycles_since_bullet_ * cell_->cycle_s();
  cycles_since_bullet_ = 0;
  const PlanarPose tcp = cell_->measured();
  const IkResult ik = solve_tool_down(model_, placement_, tcp.x_m, tcp.y_m, tcp.yaw_rad, q_command_);
  if (ik.converged) q_command_ = ik.q;
  bullet_->step(q_command_);
  read_joints(tcp.yaw_rad);
  return axes_.power_w.sum() * moved_s;
}

task::StepOutcome SimWorld::apply_realistic(const Eigen::Vector2d& step_m, bool camera_frame, double dyaw_rad) {
  const RealismProfile& r = cell_profile_;
  const double start_s = cell_->time_s();
  double energy_j = 0;
  // settle: the action answers an image taken at rest delay_s ago (camera, inference); the
  // arm holds its goal meanwhile.
  const int latency_cycles = settle_mode() ? cycles_for(frame_.delay_s) : 0;
  for (int k = 0; k < latency_cycles; ++k) energy_j += run_cell_cycle();
  // The step is added to the goal, chained from the previous goal as the gateway does while
  // the TCP still moves. An unreachable goal is not taken (the TCP stops short).
  const Eigen::Vector2d step_workbench =
      camera_frame ? task::camera_to_workbench(step_m, commanded_tcp_.yaw_rad) : step_m;
  const PlanarPose wanted = advance(commanded_tcp_, step_workbench, dyaw_rad, config_.heading, motion_limits(config_));
  const IkResult goal_ik = solve_tool_down(model_, placement_, wanted.x_m, wanted.y_m, wanted.yaw_rad, q_goal_);
  if (goal_ik.converged) {
    cell_->command(wanted.position_m() - commanded_tcp_.position_m(), wanted.yaw_rad - commanded_tcp_.yaw_rad);
    q_goal_ = goal_ik.q;
  }
  if (settle_mode()) {
    // As the gateway: the step ends once commands and arm have arrived, or at the timeout.
    const int max_cycles = static_cast<int>(std::ceil(r.step_timeout_s / cell_->cycle_s()));
    // (The first cycle resolves the action into a goal: settled() before it is the last step's.)
    for (int k = 1; k <= max_cycles; ++k) {
      energy_j += run_cell_cycle();
      if (cell_->settled()) break;
    }
  } else {
    for (int k = 1; k <= servo_cycles(); ++k) energy_j += run_cell_cycle();
  }
  // The camera's next frame: lost, it comes a frame period later (the arm moves on).
  frame_ = draw_frame_timing(r, frame_rng_);
  for (int k = 0; k < cycles_for(frame_.wait_s); ++k) energy_j += run_cell_cycle();
  energy_j += move_bullet_to_cell();
  if (goal_ik.converged) commanded_tcp_ = cell_->goal();  // as the limiter resolved it (A range)
  if (next_waypoint_ < path_.waypoints_m.size()) ++next_waypoint_;
  return tracker_.on_step(measured_tcp_.position_m(), cell_->time_s() - start_s, energy_j);
}

void SimWorld::observe_realistic(const PlanarPose& shift, uint8_t* rgb_out) {
  const RealismProfile& r = cell_profile_;
  // stream: the middle of the exposure, delay_s before the next step's motion begins;
  // settle: the exposure ends as the arm has settled (the next action comes delay_s later).
  const double now_s = cell_->time_s() - frame_.older_s;  // a repeated frame is one frame older
  const double t_mid_s = settle_mode() ? now_s - r.exposure_s / 2 : now_s - frame_.delay_s;
  auto camera_at = [&](double t_s) {
    PlanarPose tcp = history_.at(t_s);
    tcp.x_m += shift.x_m;
    tcp.y_m += shift.y_m;
    tcp.yaw_rad += shift.yaw_rad;
    return camera_pose(tcp, mount_);
  };
  std::vector<PlanarPose> poses;
  const bool moving =
      r.exposure_s > 0 && r.blur_samples > 1 &&
      motion_px(camera_at(t_mid_s - r.exposure_s / 2), camera_at(t_mid_s + r.exposure_s / 2), config_.camera) >= 0.3;
  // Under 0.3 px of motion during the exposure a blur is invisible: one render.
  for (double t_s : exposure_times(t_mid_s, moving ? r.exposure_s : 0.0, static_cast<int>(r.blur_samples)))
    poses.push_back(camera_at(t_s));
  blur_camera_->render(poses, lighting_.gain_at(t_mid_s), rgb_out, config_.camera.noise_sd > 0 ? &noise_rng_ : nullptr);
}

}  // namespace vpf::sim
