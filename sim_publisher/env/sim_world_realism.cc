// SimWorld under a realism profile other than `ideal` (see sim_world.h and realism.h): the
// goal / set-point / measured-TCP servo, the delayed and blurred image, the camera mount
// and the lighting of the episode.
#include <algorithm>
#include <cmath>

#include "sim_publisher/env/blur_camera.h"
#include "sim_publisher/env/servo_model.h"
#include "sim_publisher/env/sim_world.h"
#include "sim_publisher/robot/kinematics.h"

namespace vpf::sim {

int SimWorld::servo_cycles() const {
  return std::max(1, static_cast<int>(std::lround(config_.control_step_s / config_.realism.rsi_cycle_s)));
}

void SimWorld::begin_realism(uint64_t seed) {
  const RealismProfile& r = config_.realism;
  if (!servo_) {
    servo_ = std::make_unique<ServoModel>(ServoParams{config_.control_step_s / servo_cycles(), r.max_speed_m_s,
                                                      r.max_accel_m_s2, config_.max_turn_rad_s, r.servo_tau_s});
  }
  servo_->reset(commanded_tcp_);
  q_goal_ = q_command_;
  // Long enough for the oldest pose an image can show, with a step to spare.
  history_ = PoseHistory(r.delay_s + r.exposure_s + 2 * config_.control_step_s);
  history_.reset(0.0, measured_tcp_);
  // The episode's cell (mount jitter, lighting) comes from its seed alone, apart from the
  // noise stream, so runs repeat per seed and differ across seeds.
  std::seed_seq cell_seed{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), 0x5EA1C311u};
  std::mt19937 rng(cell_seed);
  mount_ = draw_mount(r, rng);
  lighting_ = draw_lighting(r, config_.camera.brightness_gain, rng);
}

task::StepOutcome SimWorld::apply_realistic(const Eigen::Vector2d& step_m, bool camera_frame, double dyaw_rad) {
  // The step is added to the goal, chained from the previous goal as the robot gateway does
  // while the TCP still moves. An unreachable goal is not taken (the TCP stops short).
  const Eigen::Vector2d step_workbench =
      camera_frame ? task::camera_to_workbench(step_m, commanded_tcp_.yaw_rad) : step_m;
  const PlanarPose wanted = advance(commanded_tcp_, step_workbench, dyaw_rad, config_.heading, motion_limits(config_));
  const IkResult goal_ik = solve_tool_down(model_, placement_, wanted.x_m, wanted.y_m, wanted.yaw_rad, q_goal_);
  if (goal_ik.converged) {
    commanded_tcp_ = wanted;
    q_goal_ = goal_ik.q;
  }
  // The RSI cycles of this control step; the history keeps every cycle's measured pose.
  const int cycles = servo_cycles();
  const double t0_s = step_start_s();
  const double cycle_s = config_.control_step_s / cycles;
  for (int k = 1; k <= cycles; ++k) {
    servo_->cycle(commanded_tcp_);
    if (k < cycles) history_.push(t0_s + k * cycle_s, servo_->measured());
  }
  // Bullet takes the joints to where the lagging servo put the TCP (one IK per step).
  const PlanarPose& servo_tcp = servo_->measured();
  const IkResult ik = solve_tool_down(model_, placement_, servo_tcp.x_m, servo_tcp.y_m, servo_tcp.yaw_rad, q_command_);
  if (ik.converged) q_command_ = ik.q;
  bullet_->step(q_command_);
  read_joints(servo_tcp.yaw_rad);
  history_.push(t0_s + config_.control_step_s, measured_tcp_);
  if (next_waypoint_ < path_.waypoints_m.size()) ++next_waypoint_;
  return tracker_.on_step(measured_tcp_.position_m(), config_.control_step_s,
                          axes_.power_w.sum() * config_.control_step_s);
}

void SimWorld::observe_realistic(const PlanarPose& shift, uint8_t* rgb_out) {
  const RealismProfile& r = config_.realism;
  // The middle of the exposure, delay_s before the next step's motion begins.
  const double t_mid_s = step_start_s() - r.delay_s;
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
