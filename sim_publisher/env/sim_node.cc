#include "sim_publisher/env/sim_node.h"

#include <cstdio>
#include <filesystem>
#include <random>
#include <thread>

#include "pipeline/clock.h"
#include "pipeline/errors.h"
#include "pipeline/reader.h"
#include "pipeline/stop.h"
#include "pipeline/writer.h"
#include "sim_publisher/camera/png_writer.h"
#include "sim_publisher/env/messages.h"
#include "sim_publisher/env/sim_world.h"
#include "sim_publisher/env/sim_writers.h"

namespace vpf::sim {
namespace {

class FrameDump {  // --render-to DIR: every observation as a PNG
 public:
  explicit FrameDump(const std::string& dir) : dir_(dir) {
    if (dir_.empty()) return;
    std::error_code error;
    std::filesystem::create_directories(dir_, error);
    if (error) throw InputError("--render-to: cannot create folder '" + dir_ + "': " + error.message());
  }
  void write(const msg::Observation& obs) const {
    if (dir_.empty()) return;
    char name[96];
    std::snprintf(name, sizeof name, "/env%u_ep%04u_step%05u.png", obs.key().env_id(), obs.key().episode(),
                  obs.key().step());
    write_png(dir_ + name, obs.pixels().data(), 64, 64);
  }

 private:
  std::string dir_;
};

const char* reason_text(msg::EndReason reason) {
  switch (reason) {
    case msg::END_PATH_COMPLETE:
      return "path complete";
    case msg::END_OFF_TRACK:
      return "off track";
    case msg::END_STEP_LIMIT:
      return "step limit";
    case msg::END_STOPPED:
      return "stopped";
    default:
      return "running";
  }
}

void print_episode_line(const SimConfig& config, const SimWorld& world, uint32_t episode, double wall_s) {
  if (config.quiet) return;
  const task::EpisodeTracker& e = world.episode();
  std::fprintf(stderr,
               "vpf sim [env %u]: episode %u '%s' %s: %u steps, %s, mean distance %.2f mm, reward %.0f, "
               "energy %.1f J, %.2f s simulated in %.2f s (%.0f steps/s)\n",
               config.env_id, episode, world.path().name.c_str(), world.direction() > 0 ? "+x" : "-x", e.steps(),
               reason_text(e.end_reason()), e.mean_distance_m() * 1e3, e.total_reward(), e.energy_j(), e.duration_s(),
               wall_s, wall_s > 0 ? e.steps() / wall_s : 0.0);
}

void pace(const SimConfig& config, int64_t start_ns, uint64_t steps_done) {
  if (config.rate_hz <= 0) return;
  const int64_t due_ns = start_ns + static_cast<int64_t>(steps_done * 1e9 / config.rate_hz);
  const int64_t wait_ns = due_ns - steady_clock_ns();
  if (wait_ns > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(wait_ns));
}

bool close_requested(Reader<msg::EnvCommand>& commands, uint32_t env_id) {
  bool close = false;
  commands.take_each(
      [&](const Sample<msg::EnvCommand>& s) {
        if ((s.data.env_id() == env_id || s.data.env_id() == msg::ALL_ENVS) && s.data.kind() == msg::COMMAND_CLOSE)
          close = true;
      },
      std::chrono::nanoseconds(0));
  return close;
}

// Corrective supervision: K samples off the path beside the TCP, each labelled with the
// expert step from there back toward the next waypoint, at the gain the cell's dead time
// allows (the robot itself does not move).
bool publish_corrective(const SimConfig& config, SimWorld& world, uint32_t episode, uint32_t step, std::mt19937_64& rng,
                        msg::Observation& observation, SimWriters& writers, Writer<msg::Action>& actions) {
  std::uniform_real_distribution<double> lateral(-config.corrective_offset_m, config.corrective_offset_m);
  std::uniform_real_distribution<double> yaw(-config.corrective_yaw_rad, config.corrective_yaw_rad);
  for (uint32_t k = 0; k < config.corrective_per_step; ++k) {
    const PlanarPose pose = world.perturbed_pose(lateral(rng), yaw(rng));
    const msg::StepKey key =
        step_key(config.env_id, episode, kCorrectiveStepBase + step * config.corrective_per_step + k);
    observation.key(key);
    observation.stamp_ns(world.sim_time_ns());
    msg::TcpPose tcp;
    tcp.x_m(pose.x_m);
    tcp.y_m(pose.y_m);
    tcp.z_m(world.tcp_height_m());
    tcp.yaw_rad(pose.yaw_rad);
    observation.tcp(tcp);
    world.observe_at(pose, observation.pixels().data());
    msg::Action action = expert_action_message(world, key, config.camera_frame_actions);
    const Eigen::Vector2d step_m = world.corrective_step_from(pose, config.camera_frame_actions);
    action.dx_m(step_m.x());
    action.dy_m(step_m.y());
    if (!writers.write_observation(observation) || !actions.write(action)) return false;
  }
  return true;
}

}  // namespace

RunSummary run_expert(const SimConfig& config, Participant& participant) {
  SimWorld world(config);
  SimWriters writers(participant);
  if (config.batch_observations) writers.batch_observations(participant);
  writers.publish_env_info(config);  // before any sample: the trainer records it in checkpoints
  Writer<msg::Action> actions(participant);
  Reader<msg::EnvCommand> commands(participant);
  FrameDump frames(config.render_to_dir);

  if (config.wait_subscribers > 0) {
    if (!config.quiet)
      std::fprintf(stderr,
                   "vpf sim [env %u]: waiting for %u subscriber(s) of vpf/observation (--wait-subscribers 0 to skip)\n",
                   config.env_id, config.wait_subscribers);
    const auto timeout = std::chrono::milliseconds(static_cast<int64_t>(config.wait_timeout_s * 1e3));
    const bool matched = writers.observation_batches
                             ? writers.observation_batches->wait_for_readers(config.wait_subscribers, timeout)
                             : writers.observation.wait_for_readers(config.wait_subscribers, timeout);
    if (!matched && !stop_requested())
      std::fprintf(stderr, "vpf sim [env %u]: warning: no subscriber after %.0f s, publishing anyway\n", config.env_id,
                   config.wait_timeout_s);
    // The matched reader also needs the other topics matched before the first sample.
    actions.wait_for_readers(config.wait_subscribers, std::chrono::seconds(2));
  }

  RunSummary summary;
  const int64_t start_ns = steady_clock_ns();
  msg::Observation observation;
  std::mt19937_64 rng(config.seed ^ 0xC0441EC7ull);
  for (uint32_t episode = 0; episode < config.episodes && !stop_requested(); ++episode) {
    const int direction = config.alternate_directions && episode % 2 ? -config.direction : config.direction;
    const uint64_t seed = config.seed + episode;
    const int64_t episode_start_ns = steady_clock_ns();
    world.begin_episode(config.path, direction, seed);
    writers.episode.write(episode_message(world, config.env_id, episode, msg::EPISODE_BEGIN, msg::MODE_COLLECT, seed));
    for (uint32_t step = 0; !world.expert_done() && !stop_requested(); ++step) {
      const msg::StepKey key = step_key(config.env_id, episode, step);
      // Corrective samples go first: a reader that has the on-path pair of the last step
      // then has every sample of the episode (each topic is delivered in order).
      if (!publish_corrective(config, world, episode, step, rng, observation, writers, actions)) break;
      fill_observation(world, key, observation);
      const msg::Action action = expert_action_message(world, key, config.camera_frame_actions);
      if (!writers.write_observation(observation) || !actions.write(action)) break;
      frames.write(observation);
      const task::StepOutcome outcome = world.apply({action.dx_m(), action.dy_m()}, config.camera_frame_actions, 0.0);
      writers.step_result.write(step_result_message(world, key, outcome));
      writers.robot_state.write(robot_state_message(world, key));
      pace(config, start_ns, summary.steps + step + 1);
      if (outcome.ended() && outcome.reason != msg::END_PATH_COMPLETE) break;
    }
    world.stop_episode();  // no-op when it already ended
    writers.flush_observations();
    writers.episode.write(episode_message(world, config.env_id, episode, msg::EPISODE_END, msg::MODE_COLLECT, seed));
    print_episode_line(config, world, episode, (steady_clock_ns() - episode_start_ns) * 1e-9);
    summary.add_episode(world.episode());
    if (close_requested(commands, config.env_id)) break;
  }
  summary.wall_s = (steady_clock_ns() - start_ns) * 1e-9;
  writers.flush();
  actions.wait_acknowledged(std::chrono::seconds(10));
  return summary;
}

void RunSummary::add_episode(const task::EpisodeTracker& episode) {
  const double distance_sum_m = mean_distance_m * steps + episode.mean_distance_m() * episode.steps();
  steps += episode.steps();
  mean_distance_m = steps ? distance_sum_m / steps : 0.0;
  energy_j += episode.energy_j();
  episodes += 1;
  if (episode.end_reason() == msg::END_PATH_COMPLETE) completed += 1;
}

std::string describe(const RunSummary& s) {
  char text[384];
  std::snprintf(text, sizeof text,
                "episodes %u (completed %u), steps %llu, mean distance to path %.3f mm, axis energy %.1f J, "
                "wall %.2f s (%.0f steps/s)",
                s.episodes, s.completed, static_cast<unsigned long long>(s.steps), s.mean_distance_m * 1e3, s.energy_j,
                s.wall_s, s.wall_s > 0 ? s.steps / s.wall_s : 0.0);
  std::string line = text;
  if (s.stale_actions) line += ", stale actions ignored " + std::to_string(s.stale_actions);
  if (s.invalid_actions) line += ", non-finite actions ignored " + std::to_string(s.invalid_actions);
  if (s.rejected_resets) line += ", resets refused " + std::to_string(s.rejected_resets);
  return line;
}

}  // namespace vpf::sim
