#pragma once
// Closed-loop evaluation of a policy against a running env over DDS (vpf eval --drive-env K):
// `vpf sim --mode env --env-id K` or `vpf gateway` on the real robot. Per run: a RESET
// (MODE_EVAL, the run's direction and seed) on vpf/env_command, then for every
// vpf/observation of the episode the policy's step as a SOURCE_POLICY vpf/action, until the
// vpf/step_result that ends it. The trace is the env's own numbers: Eq. 10 distances,
// progress and the TCP after each step from vpf/step_result, axis power from
// vpf/robot_state (when the env publishes it per step), energy and duration from the
// episode's END on vpf/episode. So the same JSON and figures as the in-process eval.
//
// Robustness, as the PPO collector's: a reset or an action unanswered after resend_s is sent
// again (the env ignores a duplicate action as stale); a newer episode's first observation
// (a resent reset restarted it) restarts the run. No answer within wait_timeout_s is an
// InputError naming the env id and the DDS domain. Torch-free: the policy is a function.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "idl/vpf_topics.h"
#include "pipeline/participant.h"
#include "trainer/eval/run_trace.h"

namespace vpf::policy {

// What drives a run: an observation (image, the TCP pose it was taken at, its step) and the
// step returned last in this run (zero at first) -> the next step, in DriveEnvOptions::frame.
using StepPolicy = std::function<Eigen::Vector2d(const msg::Observation& obs, const Eigen::Vector2d& previous_step_m)>;
// A camera-image policy (a checkpoint's) as a StepPolicy.
StepPolicy image_policy(eval::Policy policy);

struct DriveEnvOptions {
  uint32_t env_id = 0;
  std::string path = "test";                   // what the reset asks the env for: a built-in name or a CSV file
  uint32_t max_steps = 0;                      // 0: the env's default
  msg::ActionFrame frame = msg::FRAME_CAMERA;  // of the policy's steps (the checkpoint's)
  double wait_timeout_s = 30;                  // an env silent this long (or never there) is an error
  double resend_s = 1.0;
  std::string checkpoint;          // for messages
  std::string policy_conventions;  // the checkpoint's: checked against the env's vpf/env_info
  bool fresh_env = false;          // started for this runner: no earlier episodes to skip
};

class EnvEvalRunner {
 public:
  // Waits (up to wait_timeout_s) until env K's readers and writers have matched; none is an
  // InputError naming the env id and the domain. Then checks the env's conventions against
  // the policy's (trainer/data/env_conventions.h): a difference is an InputError.
  EnvEvalRunner(Participant& participant, const DriveEnvOptions& options);
  ~EnvEvalRunner();
  EnvEvalRunner(const EnvEvalRunner&) = delete;
  EnvEvalRunner& operator=(const EnvEvalRunner&) = delete;

  // One episode to its end. A non-finite step from the policy is an InputError naming the step.
  eval::RunTrace run_one(const StepPolicy& policy, int direction, uint64_t seed);
  // Wall time of every policy call so far (ms), for the latency percentiles.
  const std::vector<double>& inference_ms() const { return inference_ms_; }
  // Per step, from the action sent to the env's answer taken (ms): see EvalResult::env_step.
  const std::vector<double>& env_step_ms() const { return env_step_ms_; }
  void close_env();  // COMMAND_CLOSE: the env exits (vpf eval leaves it running by default)
  const std::string& conventions_note() const { return conventions_note_; }  // "" or a line for the banner

 private:
  struct Impl;
  void fail_if_stopped_or_refused(std::optional<uint32_t> episode, uint32_t steps_done, double since_reset_s,
                                  const std::string& env_text);
  DriveEnvOptions options_;
  std::unique_ptr<Impl> impl_;
  std::optional<uint32_t> last_episode_;     // the env's newest episode seen, across runs
  std::optional<uint32_t> episodes_before_;  // the env's newest episode before this runner
  std::vector<double> inference_ms_;
  std::vector<double> env_step_ms_;
  std::string conventions_note_;
};

}  // namespace vpf::policy
