#include "sim_publisher/env/messages.h"

namespace vpf::sim {

msg::StepKey step_key(uint32_t env_id, uint32_t episode, uint32_t step) {
  msg::StepKey key;
  key.env_id(env_id);
  key.episode(episode);
  key.step(step);
  return key;
}

msg::TcpPose tcp_message(const SimWorld& world) {
  msg::TcpPose pose;
  pose.x_m(world.tcp().x_m);
  pose.y_m(world.tcp().y_m);
  pose.z_m(world.tcp_height_m());
  pose.yaw_rad(world.tcp().yaw_rad);
  return pose;
}

void fill_observation(SimWorld& world, const msg::StepKey& key, msg::Observation& out) {
  out.key(key);
  out.stamp_ns(world.sim_time_ns());
  out.tcp(tcp_message(world));
  world.observe(out.pixels().data());
}

msg::StepResult step_result_message(const SimWorld& world, const msg::StepKey& key, const task::StepOutcome& outcome) {
  msg::StepResult result;
  result.key(key);
  result.stamp_ns(world.sim_time_ns());
  result.reward(outcome.reward);
  result.distance_m(outcome.distance_m);
  result.progress(outcome.progress);
  result.done(outcome.reason == msg::END_PATH_COMPLETE || outcome.reason == msg::END_OFF_TRACK);
  result.truncated(outcome.reason == msg::END_STEP_LIMIT);
  result.reason(outcome.reason);
  result.tcp(tcp_message(world));
  return result;
}

msg::PathState path_state_message(const SimWorld& world, const msg::StepKey& key) {
  const task::EpisodeTracker& episode = world.episode();
  const task::PathRelativePose rel =
      task::relative_to_path(episode.path_index(), world.tcp().position_m(), world.tcp().yaw_rad,
                             episode.arc_length_m(), episode.progress_window_m());
  msg::PathState state;
  state.key(key);
  state.stamp_ns(world.sim_time_ns());
  state.lateral_offset_m(rel.lateral_offset_m);
  state.heading_error_rad(rel.heading_error_rad);
  state.to_go_m(rel.to_go_m);
  state.progress(rel.progress);
  return state;
}

msg::RobotState robot_state_message(const SimWorld& world, const msg::StepKey& key) {
  msg::RobotState state;
  state.key(key);
  state.stamp_ns(world.sim_time_ns());
  state.tcp(tcp_message(world));
  const AxisState& axes = world.axes();
  for (int i = 0; i < kRobotDof; ++i) {
    state.joint_position_rad()[i] = axes.position_rad[i];
    state.joint_velocity_rad_s()[i] = axes.velocity_rad_s[i];
    state.joint_torque_nm()[i] = axes.torque_nm[i];
    state.axis_power_w()[i] = axes.power_w[i];
  }
  state.energy_j(world.episode().energy_j());
  return state;
}

msg::Episode episode_message(const SimWorld& world, uint32_t env_id, uint32_t episode, msg::EpisodeEvent event,
                             msg::EpisodeMode mode, uint64_t seed) {
  const task::EpisodeTracker& tracker = world.episode();
  msg::Episode message;
  message.env_id(env_id);
  message.episode(episode);
  message.event(event);
  message.mode(mode);
  message.path_name(world.path().name);
  message.direction(world.direction());
  message.seed(seed);
  message.steps(tracker.steps());
  message.total_reward(tracker.total_reward());
  message.mean_distance_m(tracker.mean_distance_m());
  message.energy_j(tracker.energy_j());
  message.duration_s(tracker.duration_s());
  message.reason(tracker.end_reason());
  return message;
}

msg::Action expert_action_message(const SimWorld& world, const msg::StepKey& key, bool camera_frame) {
  const Eigen::Vector2d step = world.expert_step(camera_frame);
  msg::Action action;
  action.key(key);
  action.dx_m(step.x());
  action.dy_m(step.y());
  action.dyaw_rad(0.0);
  action.frame(camera_frame ? msg::FRAME_CAMERA : msg::FRAME_WORKBENCH);
  action.source(msg::SOURCE_EXPERT);
  action.log_prob(0.0);
  action.value(0.0);
  return action;
}

}  // namespace vpf::sim
