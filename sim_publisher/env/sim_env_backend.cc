#include "sim_publisher/env/sim_env_backend.h"

#include "sim_publisher/env/messages.h"

namespace vpf::sim {

SimEnvBackend::SimEnvBackend(const SimConfig& config, Participant& participant)
    : config_(config), world_(config), robot_states_(participant), current_path_(config.path) {}

std::string SimEnvBackend::log_prefix() const { return "vpf sim [env " + std::to_string(config_.env_id) + "]"; }

env::EpisodeStart SimEnvBackend::begin(const env::EpisodeRequest& request) {
  const std::string path = request.path.empty() ? current_path_ : request.path;
  world_.begin_episode(path, request.direction, request.seed, request.max_steps);  // throws for a bad path
  current_path_ = path;
  return {world_.path().name, world_.direction()};
}

env::Readiness SimEnvBackend::observe(const msg::StepKey& key, msg::Observation& out,
                                      std::optional<msg::PathState>& path_state) {
  path_state = path_state_message(world_, key);
  fill_observation(world_, key, out);
  return env::Readiness::kReady;
}

void SimEnvBackend::start_step(const msg::Action& action) {
  const task::StepOutcome outcome =
      world_.apply({action.dx_m(), action.dy_m()}, action.frame() == msg::FRAME_CAMERA, action.dyaw_rad());
  robot_states_.write(robot_state_message(world_, action.key()));
  step_ = env::StepReport{outcome, tcp_message(world_), world_.sim_time_ns()};
}

std::optional<env::StepReport> SimEnvBackend::finish_step() {
  std::optional<env::StepReport> done;
  done.swap(step_);
  return done;
}

void SimEnvBackend::end(msg::EndReason reason) {
  if (reason == msg::END_STOPPED) world_.stop_episode();
  summary_.add_episode(world_.episode());
}

env::EpisodeMeasures SimEnvBackend::measures() const {
  return {world_.episode().energy_j(), world_.episode().duration_s()};
}

}  // namespace vpf::sim
