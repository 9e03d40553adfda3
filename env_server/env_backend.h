#pragma once
// What an environment must do for vpf's lock-step env protocol (env_server.h), apart from
// DDS: start an episode, show the current picture, carry out one action, and stop. Two
// backends exist: the Bullet world (`vpf sim --mode env`) and the real robot over RSI
// (`vpf gateway`). The protocol itself (resets, stale and non-finite actions, episode
// numbering, BEGIN/END, refusals, env_info) lives once in EnvServer, so the gateway is a
// twin of the simulation by construction.
//
// The calls are asynchronous where a robot needs time: observe() and finish_step() may
// answer "not yet" (each waits at most about a millisecond), and EnvServer polls again.
// A simulation answers at once.

#include <cstdint>
#include <optional>
#include <string>

#include "idl/vpf_topics.h"
#include "pipeline/conventions.h"
#include "task/episode_tracker.h"

namespace vpf::env {

// A reset on vpf/env_command, as a backend needs it.
struct EpisodeRequest {
  std::string path;    // "" : the backend's current path
  int direction = +1;  // +1 or -1
  std::uint64_t seed = 0;
  std::uint32_t max_steps = 0;  // 0: the backend's rule for the path
};

struct EpisodeStart {
  std::string path_name;  // as vpf/episode names it
  int direction = +1;
};

// One finished step: its score (task/episode_tracker.h) and where the TCP ended.
struct StepReport {
  task::StepOutcome outcome;  // distance NaN when the env scores no path
  msg::TcpPose tcp;
  std::int64_t stamp_ns = 0;  // time since the episode began (sim time in the sim)
};

// What only the backend can measure of a whole episode.
struct EpisodeMeasures {
  double energy_j = 0;
  double duration_s = 0;
};

enum class Readiness { kNotYet, kReady, kFailed };

class EnvBackend {
 public:
  virtual ~EnvBackend() = default;

  virtual const char* kind() const = 0;         // vpf/env_info's kind: "sim", "gateway"
  virtual std::string log_prefix() const = 0;   // "vpf sim [env 3]", "vpf gateway"
  virtual Conventions conventions() const = 0;  // advertised on vpf/env_info
  // Who holds the conventions, for a refusal: "this sim", "this gateway (gateway.yaml)".
  virtual std::string conventions_owner() const = 0;

  // Starts an episode, or throws (InputError: an unknown path, no camera, ...) to refuse the
  // reset; a refused reset leaves the backend idle.
  virtual EpisodeStart begin(const EpisodeRequest& request) = 0;
  // The episode's first observation, or the one after the last step: fills `out` (stamp,
  // TCP, pixels; EnvServer sets the key) and, where the backend scores a path, `path_state`
  // for the same pose. kNotYet while it is not there (the robot driving to the start, a
  // camera frame older than the step); kFailed (with failure()) ends the episode as stopped.
  virtual Readiness observe(const msg::StepKey& key, msg::Observation& out,
                            std::optional<msg::PathState>& path_state) = 0;
  // Begins the step `action` asks for (finite, for the current step).
  virtual void start_step(const msg::Action& action) = 0;
  // The step's result once it is done, nullopt while the robot still moves.
  virtual std::optional<StepReport> finish_step() = 0;
  // The episode ends (`reason`: the last step's, or END_STOPPED from outside): brake, stop
  // the clock.
  virtual void end(msg::EndReason reason) = 0;
  virtual EpisodeMeasures measures() const = 0;
  // Why observe() failed, one line.
  virtual std::string failure() const { return "the environment failed"; }
};

}  // namespace vpf::env
