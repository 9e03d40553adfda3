// `vpf sim --mode env`: the simulation as a lock-step RL environment on DDS.
#include <cmath>
#include <cstdio>

#include "pipeline/clock.h"
#include "pipeline/errors.h"
#include "pipeline/reader.h"
#include "pipeline/stop.h"
#include "pipeline/writer.h"
#include "sim_publisher/env/messages.h"
#include "sim_publisher/env/sim_node.h"
#include "sim_publisher/env/sim_world.h"
#include "sim_publisher/env/sim_writers.h"

namespace vpf::sim {
namespace {

struct Reset {
  std::string path;
  int direction;
  uint64_t seed;
  msg::EpisodeMode mode;
  uint32_t max_steps;
};

class EnvSession {
 public:
  EnvSession(const SimConfig& config, Participant& participant)
      : config_(config), world_(config), writers_(participant), path_states_(participant), actions_(participant),
        commands_(participant) {}

  RunSummary run() {
    const int64_t start_ns = steady_clock_ns();
    writers_.publish_env_info(config_);
    if (config_.autostart) begin({config_.path, config_.direction, config_.seed, msg::MODE_ROLLOUT, 0});
    if (!config_.quiet)
      std::fprintf(stderr, "vpf sim [env %u]: ready, waiting for %s on vpf/env_command\n", config_.env_id,
                   running_ ? "actions on vpf/action or a reset" : "a reset");
    while (!stop_requested() && !closed_) {
      handle_commands();
      // Also while idle: every env reads every env's actions, and a reader that stops taking
      // fills its history and blocks the trainer's reliable writer for all envs.
      handle_actions(running_ ? std::chrono::milliseconds(5) : std::chrono::milliseconds(0));
    }
    if (running_) end_episode(true);
    summary_.wall_s = (steady_clock_ns() - start_ns) * 1e-9;
    writers_.flush(std::chrono::seconds(5));
    path_states_.wait_acknowledged(std::chrono::seconds(5));
    return summary_;
  }

 private:
  bool for_me(uint32_t env_id) const { return env_id == config_.env_id || env_id == msg::ALL_ENVS; }

  void handle_commands() {
    // While idle, block briefly here; while running, actions are what we wait on.
    const auto timeout = running_ ? std::chrono::nanoseconds(0) : std::chrono::nanoseconds(kStopPollInterval);
    commands_.take_each(
        [&](const Sample<msg::EnvCommand>& s) {
          if (!for_me(s.data.env_id())) return;
          if (s.data.kind() == msg::COMMAND_CLOSE) {
            closed_ = true;
            return;
          }
          if (running_) end_episode(true);
          try {
            check_policy_conventions(s.data.policy_conventions());
            begin({s.data.path().empty() ? current_path_ : s.data.path(), s.data.direction() < 0 ? -1 : +1,
                   s.data.seed(), s.data.mode(), s.data.max_steps()});
          } catch (const std::exception& e) {
            // A bad reset (unknown path file, unreachable path) must not end the environment.
            ++summary_.rejected_resets;
            std::fprintf(stderr, "vpf sim [env %u]: reset refused: %s\n", config_.env_id, e.what());
            writers_.publish_env_info(config_, e.what());
            refused_ = true;
            return;
          }
          if (refused_) writers_.publish_env_info(config_);  // an accepted reset clears the refusal
          refused_ = false;
        },
        timeout);
  }

  // A reset from a policy trained under other conventions: refused (InputError, one line).
  void check_policy_conventions(const std::string& text) const {
    if (text.empty()) return;
    const std::string mismatch =
        convention_mismatch(conventions_from_text(text, "vpf/env_command"), sim_conventions(config_));
    if (!mismatch.empty()) throw InputError("the policy's conventions differ from this sim's: " + mismatch);
  }

  void handle_actions(std::chrono::milliseconds timeout) {
    actions_.take_each(
        [&](const Sample<msg::Action>& s) {
          const msg::Action& a = s.data;
          if (!running_ || !for_me(a.key().env_id())) return;
          if (a.key().episode() != episode_ || a.key().step() != step_) {
            ++summary_.stale_actions;  // an answer to an older observation: ignore it
            return;
          }
          if (!std::isfinite(a.dx_m()) || !std::isfinite(a.dy_m()) || !std::isfinite(a.dyaw_rad())) {
            if (summary_.invalid_actions++ == 0)
              std::fprintf(stderr, "vpf sim [env %u]: ignoring an action with non-finite values (episode %u step %u)\n",
                           config_.env_id, episode_, step_);
            return;
          }
          apply(a);
        },
        timeout);
  }

  void begin(const Reset& reset) {
    current_path_ = reset.path;
    seed_ = reset.seed;
    mode_ = reset.mode;
    world_.begin_episode(reset.path, reset.direction, reset.seed, reset.max_steps);
    episode_ = next_episode_++;
    step_ = 0;
    running_ = true;
    episode_start_ns_ = steady_clock_ns();
    writers_.episode.write(episode_message(world_, config_.env_id, episode_, msg::EPISODE_BEGIN, mode_, seed_));
    publish_observation();
  }

  void publish_observation() {
    const msg::StepKey key = step_key(config_.env_id, episode_, step_);
    // First, so a trainer that waits for both usually has it when the image arrives.
    path_states_.write(path_state_message(world_, key));
    fill_observation(world_, key, observation_);
    writers_.observation.write(observation_);
  }

  void apply(const msg::Action& action) {
    const msg::StepKey key = action.key();
    const task::StepOutcome outcome =
        world_.apply({action.dx_m(), action.dy_m()}, action.frame() == msg::FRAME_CAMERA, action.dyaw_rad());
    writers_.step_result.write(step_result_message(world_, key, outcome));
    writers_.robot_state.write(robot_state_message(world_, key));
    ++step_;
    if (outcome.ended()) end_episode(false);
    else publish_observation();
  }

  void end_episode(bool stopped) {
    if (stopped) world_.stop_episode();
    writers_.episode.write(episode_message(world_, config_.env_id, episode_, msg::EPISODE_END, mode_, seed_));
    const task::EpisodeTracker& e = world_.episode();
    if (!config_.quiet)
      std::fprintf(stderr, "vpf sim [env %u]: episode %u: %u steps, mean distance %.2f mm, reward %.0f (%.1f s wall)\n",
                   config_.env_id, episode_, e.steps(), e.mean_distance_m() * 1e3, e.total_reward(),
                   (steady_clock_ns() - episode_start_ns_) * 1e-9);
    summary_.add_episode(e);
    running_ = false;
  }

  SimConfig config_;
  SimWorld world_;
  SimWriters writers_;
  Writer<msg::PathState> path_states_;  // env mode only: the expert never writes it
  Reader<msg::Action> actions_;
  Reader<msg::EnvCommand> commands_;
  msg::Observation observation_;
  RunSummary summary_;
  std::string current_path_ = config_.path;
  uint64_t seed_ = 0;
  msg::EpisodeMode mode_ = msg::MODE_ROLLOUT;
  uint32_t episode_ = 0, next_episode_ = 0, step_ = 0;
  bool running_ = false, closed_ = false, refused_ = false;
  int64_t episode_start_ns_ = 0;
};

}  // namespace

RunSummary run_env(const SimConfig& config, Participant& participant) {
  return EnvSession(config, participant).run();
}

}  // namespace vpf::sim
