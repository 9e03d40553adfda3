#pragma once
// vpf's lock-step env protocol, written once: a vpf/env_command reset begins an episode
// (after ending a running one as stopped), each observation waits for the vpf/action of its
// own (episode, step), and every step answers with vpf/step_result and the next observation
// until the episode ends. Actions for another step are stale and dropped, non-finite ones
// ignored; a reset that cannot start (a bad path, the policy's conventions differ) is refused
// with the reason on vpf/env_info and the env goes on. Backends (env_backend.h) supply the
// world: `vpf sim --mode env` and `vpf gateway` serve the same protocol through this class.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "env_server/env_backend.h"
#include "pipeline/participant.h"
#include "pipeline/reader.h"
#include "pipeline/writer.h"

namespace vpf::env {

struct EnvServerCounters {
  std::uint64_t episodes = 0, steps = 0, stale_actions = 0, invalid_actions = 0, refused_resets = 0;
};

struct EnvServerOptions {
  std::uint32_t env_id = 0;
  // How long poll() waits for an action, and for a command while idle.
  std::chrono::nanoseconds action_wait = std::chrono::milliseconds(5);
  std::chrono::nanoseconds idle_wait = std::chrono::milliseconds(50);
  bool log_episodes = true;  // one stderr line per finished episode
};

class EnvServer {
 public:
  EnvServer(const EnvServerOptions& options, Participant& participant, EnvBackend& backend);
  ~EnvServer();

  // One pass: commands, actions, the backend's progress. Waits at most the options' waits.
  void poll();
  // Begins an episode as a reset would (vpf sim --autostart). False if refused.
  bool begin(const EpisodeRequest& request, msg::EpisodeMode mode);
  void stop_episode();  // a running episode ends as STOPPED (shutdown)
  // Every reliable reader has every sample, or the timeout passed (false).
  bool flush(std::chrono::milliseconds timeout);

  bool closed() const { return closed_; }  // a COMMAND_CLOSE arrived
  bool running() const { return phase_ != Phase::kIdle; }
  const EnvServerCounters& counters() const { return counters_; }
  const std::string& refusal() const { return refused_; }

 private:
  enum class Phase { kIdle, kObserving, kAwaitAction, kStepping };

  bool for_me(std::uint32_t env_id) const;
  void handle_commands(std::chrono::nanoseconds timeout);
  void handle_actions(std::chrono::nanoseconds timeout);
  void check_policy_conventions(const std::string& text) const;
  void refuse(const std::string& why);
  void publish_env_info();
  void advance();  // as far as the backend allows without waiting
  bool try_observe();
  bool try_finish_step();
  void end_episode(msg::EndReason reason);
  msg::Episode episode_message(msg::EpisodeEvent event) const;
  msg::StepKey key() const;

  EnvServerOptions options_;
  EnvBackend& backend_;
  Writer<msg::Observation> observations_;
  Writer<msg::StepResult> step_results_;
  Writer<msg::PathState> path_states_;
  Writer<msg::Episode> episodes_;
  Writer<msg::EnvInfo> env_info_;
  Reader<msg::Action> actions_;
  Reader<msg::EnvCommand> commands_;
  std::unique_ptr<msg::Observation> observation_;  // 12 KB: reused
  std::optional<msg::PathState> path_state_;

  Phase phase_ = Phase::kIdle;
  bool closed_ = false;
  std::string refused_;  // the last refusal, for vpf/env_info ("" after an accepted reset)
  EpisodeStart start_;
  std::uint64_t seed_ = 0;
  msg::EpisodeMode mode_ = msg::MODE_ROLLOUT;
  std::uint32_t episode_ = 0, next_episode_ = 0, step_ = 0;
  double total_reward_ = 0, distance_sum_m_ = 0;
  std::int64_t episode_start_ns_ = 0;
  EnvServerCounters counters_;
};

}  // namespace vpf::env
