#pragma once
// The DDS side of driving envs (env_server/: `vpf sim --mode env`, `vpf gateway`):
// writes vpf/env_command (RESET / CLOSE) and vpf/action, reads vpf/observation and
// vpf/step_result, and vpf/path_state when asked to (an asymmetric critic's input: a reader
// that is never taken from would block the sims' reliable writers). Translation only; the lock-step bookkeeping is
// RolloutCollector's. Samples of env ids not in the list (another trainer's, an expert sim's) are dropped and counted.
// Torch-free.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "idl/vpf_topics.h"
#include "pipeline/participant.h"

namespace vpf::trainer {

struct ResetSpec {
  std::string path;    // "train", "test" or a CSV file
  int direction = +1;  // +1 / -1
  uint64_t seed = 0;
  uint32_t max_steps = 0;                     // 0: the env's default
  msg::EpisodeMode mode = msg::MODE_ROLLOUT;  // MODE_EVAL: a policy without exploration (vpf eval --drive-env)
  std::string policy_conventions;             // the policy's (pipeline/conventions.h text): the env refuses a mismatch
};

class EnvDriver {
 public:
  EnvDriver(Participant& participant, std::vector<uint32_t> env_ids, bool read_path_state = false);
  ~EnvDriver();
  EnvDriver(const EnvDriver&) = delete;
  EnvDriver& operator=(const EnvDriver&) = delete;

  // Best effort: waits until the command and action writers see a reader per env id.
  bool wait_matched(std::chrono::milliseconds timeout);
  void reset(size_t env_index, const ResetSpec& spec);
  // Whether env `env_index` has begun the episode of the last reset() to it: a BEGIN on
  // vpf/episode newer than the newest one seen at that reset, with the reset's seed,
  // direction and mode. A begun reset must not be resent: the gateway first drives to the
  // path's start, and a second reset would restart that drive.
  bool reset_begun(size_t env_index);
  // Forgets what vpf/episode said of env `env_index` (a lost env: when it comes back, it
  // may be a restarted process whose episode numbers begin at 0 again).
  void forget(size_t env_index);
  void send(const msg::Action& action);
  void close_all();  // COMMAND_CLOSE to each env id

  // Delivers what arrived, waiting up to `timeout` for the first sample. The index is
  // the env's position in env_ids. Returns the number of samples delivered.
  // Path states (when read) are delivered before the observations of the same poll.
  size_t poll(const std::function<void(size_t, const msg::Observation&)>& on_observation,
              const std::function<void(size_t, const msg::StepResult&)>& on_result, std::chrono::nanoseconds timeout,
              const std::function<void(size_t, const msg::PathState&)>& on_path_state = nullptr);
  bool reads_path_state() const;
  // The newest vpf/env_info of the env at env_index (transient-local: it arrives on
  // matching), waiting up to `timeout` for the first; nullopt when none came.
  std::optional<msg::EnvInfo> env_info(size_t env_index, std::chrono::milliseconds timeout);

  const std::vector<uint32_t>& env_ids() const { return env_ids_; }
  uint32_t domain_id() const { return domain_id_; }
  uint64_t foreign_samples() const { return foreign_; }

 private:
  struct Impl;
  int index_of(uint32_t env_id) const;
  std::vector<uint32_t> env_ids_;
  uint32_t domain_id_;
  uint64_t foreign_ = 0;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vpf::trainer
