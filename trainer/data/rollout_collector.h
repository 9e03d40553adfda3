#pragma once
// Fills a PPO rollout buffer from several lock-step envs at once (paper §5): several sims
// fill the buffer in parallel. Per env the cycle is
//   RESET -> Observation(step 0) -> Action -> StepResult -> Observation(step 1) -> ...
// and a StepResult with done / truncated ends the episode, after which the env is reset
// at once while the episode budget lasts. Observations and results are paired with the
// in-flight action by StepKey (env, episode, step); anything else is stale and dropped.
// When several observations are waiting, the policy acts on all of them in one batch.
//
// Robustness [ours]: a RESET with no observation after resend_s is sent again (commands
// are volatile: one written before the env's reader matched is lost); an action with no
// result after resend_s is sent again (the env ignores a duplicate of an applied step as
// stale). An env silent for wait_timeout_s while we wait on it, while others still answer,
// is lost: the steps of its unfinished episode leave the buffer (an episode is never
// stored without its end), the run goes on with the others, and resets keep probing it
// every probe_s, so that a restarted env with that id is taken back. When every env we
// wait on is silent, that is an InputError naming the env ids and the DDS domain.
// Torch-free: the policy is a callback.

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "trainer/data/env_driver.h"
#include "trainer/learning/ppo_rollout.h"
#include "trainer/learning/reward_shaping.h"

namespace vpf::trainer {

struct PolicyStep {
  std::array<float, 2> action{};     // unclipped normalised u (stored, for the log-prob)
  std::array<float, 2> mean{};       // the policy's mean (stored, for the diagnostics)
  std::array<double, 2> action_m{};  // sent to the env
  float log_prob = 0, value = 0;
};
// Acts on n images (contiguous 64*64*3 RGB each), their direction cues (the direction of the
// step sent last in the episode, zeros at its first: data/direction_cue.h) and their path
// states (zeros unless CollectorOptions::path_state).
using PolicyFn = std::function<std::vector<PolicyStep>(const uint8_t* pixels, const DirectionCue* cues,
                                                       const CriticState* states, int64_t n)>;
using ValueFn = std::function<std::vector<float>(const uint8_t* pixels, const CriticState* states, int64_t n)>;

struct EpisodeRecord {
  int64_t ppo_episode = 0;  // 0-based, in the order episodes ended
  uint32_t env_id = 0, env_episode = 0, steps = 0;
  double total_return = 0, mean_distance_m = 0;  // return: the learner's reward (--reward)
  double env_return = 0;                         // the env's own (Eq. 9) return
  std::string end_reason;                        // path_complete, off_track, step_limit
};

struct CollectorOptions {
  ResetSpec reset;             // path, max steps; direction/seed set per episode
  int direction = 0;           // +1, -1, 0: alternate per episode
  int64_t episode_budget = 0;  // total PPO episodes of the run
  int64_t episodes_done = 0;   // already done (resume)
  msg::ActionFrame frame = msg::FRAME_CAMERA;
  double wait_timeout_s = 30, resend_s = 1.0, probe_s = 2.0;
  // Where the collector says that an env was lost or came back ("" : stderr).
  std::function<void(const std::string&)> on_notice;
  RewardKind reward = RewardKind::eq9;  // what the buffer stores (reward_shaping.h)
  // A completed path: terminal (V(next) = 0), or treated like the step limit (bootstrap
  // from the critic), so the critic is not asked how far the end is [ours].
  bool completion_terminal = true;
  // The critic sees vpf/path_state: an observation is acted on once its state has come
  // too (the driver must read them). An env that sends none is an InputError [ours].
  bool path_state = false;
};

class RolloutCollector {
 public:
  RolloutCollector(EnvDriver& driver, const CollectorOptions& options);

  // Acts and records until the buffer is full, or the episode budget is spent and every
  // env is idle. Then fills the bootstrap values (ValueFn on the observations that
  // followed the last stored step of each env). Episodes that end are reported at once.
  void fill(RolloutBuffer& buffer, const PolicyFn& policy, const ValueFn& value,
            const std::function<void(const EpisodeRecord&)>& on_episode, const std::function<bool()>& should_stop);

  int64_t episodes_done() const { return episodes_done_; }
  bool budget_spent() const { return episodes_done_ >= options_.episode_budget; }
  uint64_t env_steps() const { return env_steps_; }
  uint64_t envs_lost() const { return envs_lost_; }
  uint64_t dropped_steps() const { return dropped_steps_; }
  uint64_t stale_samples() const { return stale_; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Slot {
    bool known = false;  // an observation of this env was ever accepted (by this incarnation)
    bool lost = false;   // silent while others answered; probed with resets
    bool had_episode_when_lost = false;
    uint32_t episode_when_lost = 0;
    bool running = false;        // an episode is on (reset answered)
    bool reset_pending = false;  // reset sent, no observation yet
    uint32_t episode = 0;
    bool has_obs = false, in_flight = false;
    uint32_t obs_step = 0;
    std::vector<uint8_t> obs_pixels, act_pixels;
    CriticState state{};  // the latest vpf/path_state of this env, for (state_episode, state_step);
                          // zeros unless the driver reads path states
    bool has_state = false;
    DirectionCue cue{};  // the direction of the step sent last in this episode
    uint32_t state_episode = 0, state_step = 0;
    Transition transition;
    msg::Action action;    // last sent (resent when unanswered)
    ResetSpec reset_spec;  // last reset sent
    double ep_return = 0, ep_env_return = 0, distance_sum = 0;
    uint32_t ep_steps = 0;
    Clock::time_point sent_at;        // last reset or action sent
    Clock::time_point waiting_since;  // first send of what we wait for
  };

  ResetSpec next_reset() const;  // the episode episodes_started_ will be: direction, seed
  void start_episode(size_t i);
  void on_observation(size_t i, const msg::Observation& o, RolloutBuffer& buffer);
  void on_result(size_t i, const msg::StepResult& r, RolloutBuffer& buffer,
                 const std::function<void(const EpisodeRecord&)>& on_episode);
  void on_path_state(size_t i, const msg::PathState& p);
  bool observation_ready(const Slot& s) const;  // has an observation and (if wanted) its path state
  void act(RolloutBuffer& buffer, const PolicyFn& policy);
  void check_silence(RolloutBuffer& buffer);
  void lose(size_t i, RolloutBuffer& buffer);
  void probe_lost_envs();
  void notice(const std::string& text) const;
  void bootstrap(RolloutBuffer& buffer, const ValueFn& value);
  int64_t in_flight() const;

  EnvDriver& driver_;
  CollectorOptions options_;
  std::vector<Slot> slots_;
  int64_t episodes_started_ = 0, episodes_done_ = 0;
  uint64_t env_steps_ = 0, stale_ = 0, envs_lost_ = 0, dropped_steps_ = 0;
  std::vector<uint8_t> batch_pixels_;
  std::vector<CriticState> batch_states_;
  std::vector<DirectionCue> batch_cues_;
};

}  // namespace vpf::trainer
