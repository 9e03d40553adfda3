#include "trainer/policy/env_eval_runner.h"

#include <array>
#include <chrono>
#include <cstdio>
#include <map>
#include <thread>

#include "pipeline/errors.h"
#include "pipeline/message_names.h"
#include "pipeline/reader.h"
#include "pipeline/stop.h"
#include "trainer/data/env_conventions.h"
#include "trainer/data/env_driver.h"

namespace vpf::policy {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The episode of one run as the env reports it.
struct Episode {
  uint32_t id = 0;
  uint32_t next_obs_step = 0;  // the step of the observation that comes next
  uint32_t steps_done = 0;     // results received: the step whose result comes next
  bool has_obs = false, in_flight = false, ended = false;
  msg::Observation obs;
  msg::Action action;  // last sent (resent when unanswered)
  Eigen::Vector2d previous_step_m = Eigen::Vector2d::Zero();
  eval::RunTrace trace;
  double distance_sum_m = 0;
  double last_stamp_s = 0;
  msg::EndReason reason = msg::END_NONE;
};

}  // namespace

struct EnvEvalRunner::Impl {
  Impl(Participant& p, uint32_t env_id) : driver(p, {env_id}), episodes(p), robot_states(p) {}
  trainer::EnvDriver driver;
  Reader<msg::Episode> episodes;
  Reader<msg::RobotState> robot_states;
  // Axis power per (episode, step) as vpf/robot_state reported it; kept for the current run.
  std::map<std::pair<uint32_t, uint32_t>, std::array<double, msg::AXIS_COUNT>> power_w;
  std::map<uint32_t, msg::Episode> ends;  // END markers by episode
  std::optional<uint32_t> newest_begin;   // the env's newest BEGIN marker (its history included)
  uint64_t robot_states_seen = 0;         // of this env: it is alive (e.g. driving to a path's start)

  void take_side_topics(uint32_t env_id) {
    robot_states.take_each(
        [&](const Sample<msg::RobotState>& s) {
          if (s.data.key().env_id() != env_id) return;
          ++robot_states_seen;
          std::array<double, msg::AXIS_COUNT> p{};
          for (size_t a = 0; a < p.size(); ++a) p[a] = s.data.axis_power_w()[a];
          power_w[{s.data.key().episode(), s.data.key().step()}] = p;
        },
        std::chrono::nanoseconds(0));
    episodes.take_each(
        [&](const Sample<msg::Episode>& s) {
          if (s.data.env_id() != env_id) return;
          if (s.data.event() == msg::EPISODE_END)
            ends[s.data.episode()] = s.data;
          else if (!newest_begin || s.data.episode() > *newest_begin)
            newest_begin = s.data.episode();
        },
        std::chrono::nanoseconds(0));
  }
};

EnvEvalRunner::EnvEvalRunner(Participant& participant, const DriveEnvOptions& options)
    : options_(options), impl_(std::make_unique<Impl>(participant, options.env_id)) {
  const auto timeout = std::chrono::milliseconds(static_cast<int64_t>(options_.wait_timeout_s * 1e3));
  if (!impl_->driver.wait_matched(timeout))
    throw InputError("--drive-env " + std::to_string(options_.env_id) + ": no env answers on DDS domain " +
                     std::to_string(impl_->driver.domain_id()) + " within " +
                     std::to_string(static_cast<int>(options_.wait_timeout_s)) +
                     " s (is `vpf sim --mode env --env-id " + std::to_string(options_.env_id) +
                     "` or `vpf gateway` running on that domain?)");
  // The episode markers the env sent before us (transient-local history): not our runs'.
  const auto history_until = Clock::now() + std::chrono::milliseconds(options_.fresh_env ? 0 : 300);
  while (Clock::now() < history_until) {
    impl_->take_side_topics(options_.env_id);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  episodes_before_ = impl_->newest_begin;
  impl_->ends.clear();
  // An env publishes its info at start, so it is there as soon as the env has matched.
  conventions_note_ = trainer::check_env_conventions(impl_->driver, 0, options_.policy_conventions, options_.checkpoint,
                                                     std::chrono::seconds(3));
}

EnvEvalRunner::~EnvEvalRunner() = default;

// An episode the env ended as stopped mid-run (the gateway's camera stopped, its operator
// shut it down), or a reset it refused (vpf/env_info says why): one clear error, not a wait
// for the timeout.
void EnvEvalRunner::fail_if_stopped_or_refused(std::optional<uint32_t> episode, uint32_t steps_done,
                                               double since_reset_s, const std::string& env_text) {
  if (episode) {
    const auto end = impl_->ends.find(*episode);
    if (end != impl_->ends.end() && end->second.reason() == msg::END_STOPPED)
      throw InputError(env_text + " stopped episode " + std::to_string(*episode) + " after " +
                       std::to_string(steps_done) + " step(s) (its log says why, e.g. a camera that stopped)");
    return;
  }
  // Our reset began an episode that ended before its first observation (no camera frame).
  for (const auto& [id, end] : impl_->ends) {
    const bool ours = (!episodes_before_ || id > *episodes_before_) && (!last_episode_ || id > *last_episode_);
    if (ours && end.reason() == msg::END_STOPPED)
      throw InputError(env_text + " stopped episode " + std::to_string(id) +
                       " before its first observation (its log says why, e.g. a camera that sends no frames)");
  }
  if (since_reset_s < 0.5 * options_.resend_s) return;  // give the env time to answer first
  const std::optional<msg::EnvInfo> info = impl_->driver.env_info(0, std::chrono::milliseconds(0));
  if (info && !info->refused().empty()) throw InputError(env_text + " refused the reset: " + info->refused());
}

void EnvEvalRunner::close_env() { impl_->driver.close_all(); }

StepPolicy image_policy(eval::Policy policy) {
  return [policy = std::move(policy)](const msg::Observation& obs, const Eigen::Vector2d& previous_step_m) {
    return policy(obs.pixels().data(), previous_step_m);
  };
}

eval::RunTrace EnvEvalRunner::run_one(const StepPolicy& policy, int direction, uint64_t seed) {
  trainer::ResetSpec spec;
  spec.path = options_.path;
  spec.direction = direction;
  spec.seed = seed;
  spec.max_steps = options_.max_steps;
  spec.mode = msg::MODE_EVAL;
  spec.policy_conventions = options_.policy_conventions;
  trainer::EnvDriver& driver = impl_->driver;
  driver.reset(0, spec);
  std::optional<Episode> run;
  auto sent_at = Clock::now(), waiting_since = sent_at, acted_at = sent_at;  // acted_at: the last action's first send
  uint64_t states_seen = impl_->robot_states_seen;
  const std::string env_text =
      "env " + std::to_string(options_.env_id) + " on DDS domain " + std::to_string(driver.domain_id());

  const auto answered = [&] {  // the env's answer to the last action is in
    env_step_ms_.push_back(std::chrono::duration<double, std::milli>(waiting_since - acted_at).count());
  };
  const auto on_observation = [&](size_t, const msg::Observation& o) {
    const uint32_t episode = o.key().episode(), step = o.key().step();
    if (step == 0 && (!last_episode_ || episode > *last_episode_)) {
      // The episode our reset began (or a resent reset's newer one: the env ended the first).
      last_episode_ = episode;
      run.emplace();
      run->id = episode;
    } else if (!run || episode != run->id || step != run->next_obs_step || run->has_obs) {
      // Stale: an older episode's, or a duplicate. (The next observation may come before the
      // result of the step before it: they are two topics.)
      return;
    }
    run->obs = o;
    run->has_obs = true;
    waiting_since = Clock::now();
    if (step > 0) answered();  // step 0 answers the reset
  };
  const auto on_result = [&](size_t, const msg::StepResult& r) {
    if (!run || !run->in_flight || r.key().episode() != run->id || r.key().step() != run->steps_done) return;
    eval::RunTrace& t = run->trace;
    t.x_m.push_back(r.tcp().x_m());
    t.y_m.push_back(r.tcp().y_m());
    t.error_mm.push_back(r.distance_m() * 1e3);
    t.progress.push_back(r.progress());
    t.time_s.push_back(r.stamp_ns() * 1e-9);
    run->distance_sum_m += r.distance_m();
    run->last_stamp_s = r.stamp_ns() * 1e-9;
    run->in_flight = false;
    run->steps_done += 1;
    waiting_since = Clock::now();
    if (r.done() || r.truncated()) {
      run->ended = true;
      run->reason = r.reason();
      answered();  // the last step has no next observation
    }
  };

  while (!(run && run->ended)) {
    if (stop_requested()) throw InputError("stopped by a signal during a run on " + env_text);
    driver.poll(on_observation, on_result, std::chrono::milliseconds(5));
    impl_->take_side_topics(options_.env_id);  // also so their reliable writers never block
    fail_if_stopped_or_refused(run ? std::optional<uint32_t>(run->id) : std::nullopt, run ? run->steps_done : 0,
                               seconds_since(sent_at), env_text);
    if (run && run->has_obs && !run->in_flight) {
      const auto start = Clock::now();
      const Eigen::Vector2d step_m = policy(run->obs, run->previous_step_m);
      inference_ms_.push_back(seconds_since(start) * 1e3);
      if (!step_m.allFinite())
        throw InputError("eval: the policy returned a non-finite step at step " + std::to_string(run->next_obs_step));
      msg::Action& a = run->action;
      a.dx_m(step_m.x());
      a.dy_m(step_m.y());
      a.dyaw_rad(0);
      a.key(run->obs.key());
      a.frame(options_.frame);
      a.source(msg::SOURCE_POLICY);
      driver.send(a);
      run->previous_step_m = step_m;
      run->has_obs = false;
      run->in_flight = true;
      run->next_obs_step += 1;
      acted_at = sent_at = waiting_since = Clock::now();
    }
    // A reset the env has begun is not resent (EnvDriver::reset_begun). While the gateway
    // drives to the path's start, its robot states say it is alive.
    const bool reset_begun = !run && driver.reset_begun(0);
    if (reset_begun && impl_->robot_states_seen != states_seen) {
      states_seen = impl_->robot_states_seen;
      waiting_since = Clock::now();
    }
    // Commands are volatile and an action can meet a reader that matched late: resend.
    if (seconds_since(sent_at) >= options_.resend_s) {
      if (!run && !reset_begun)
        driver.reset(0, spec);
      else if (run->in_flight)
        driver.send(run->action);
      sent_at = Clock::now();
    }
    if (seconds_since(waiting_since) >= options_.wait_timeout_s)
      throw InputError("no answer from " + env_text + " within " +
                       std::to_string(static_cast<int>(options_.wait_timeout_s)) + " s (" +
                       (run ? "waiting at step " + std::to_string(run->steps_done) : std::string("after a reset")) +
                       "; is the env still running?)");
  }

  // The END marker follows the last result at once; energy and duration are the env's. An env
  // that reports power per step (vpf sim) may still have the last steps' vpf/robot_state in
  // flight on a loaded machine: wait for those too, within the same deadline.
  const auto power_missing = [&] {
    bool any = false, all = true;
    for (uint32_t step = 0; step < run->steps_done; ++step) {
      const bool seen = impl_->power_w.count({run->id, step}) > 0;
      any = any || seen;
      all = all && seen;
    }
    return any && !all;
  };
  const auto end_wait = Clock::now();
  impl_->take_side_topics(options_.env_id);
  while ((!impl_->ends.count(run->id) || power_missing()) && seconds_since(end_wait) < 3.0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    impl_->take_side_topics(options_.env_id);
  }
  eval::RunTrace trace = std::move(run->trace);
  trace.axis_power_w.assign(msg::AXIS_COUNT, {});
  bool power_complete = true;
  for (uint32_t step = 0; step < run->steps_done && power_complete; ++step) {
    const auto p = impl_->power_w.find({run->id, step});
    if (p == impl_->power_w.end())
      power_complete = false;
    else
      for (size_t a = 0; a < msg::AXIS_COUNT; ++a) trace.axis_power_w[a].push_back(p->second[a]);
  }
  // An env that does not report power per step (the gateway, at its own rate): no Fig. 9.
  if (!power_complete) trace.axis_power_w.assign(msg::AXIS_COUNT, {});
  impl_->power_w.clear();

  report::EvalRun& r = trace.run;
  r.direction = eval::direction_name(direction);
  r.steps = run->steps_done;
  r.mean_error_mm = r.steps ? run->distance_sum_m / r.steps * 1e3 : 0;
  r.completed = run->reason == msg::END_PATH_COMPLETE;
  r.end_reason = end_reason_name(run->reason);
  r.seed = seed;
  const auto end = impl_->ends.find(run->id);
  r.duration_s = end != impl_->ends.end() ? end->second.duration_s() : run->last_stamp_s;
  r.energy_j = end != impl_->ends.end() ? end->second.energy_j() : 0.0;
  if (end == impl_->ends.end())
    std::fprintf(stderr, "vpf eval: warning: %s sent no END on vpf/episode for episode %u: energy unknown (0)\n",
                 env_text.c_str(), run->id);
  impl_->ends.clear();
  return trace;
}

}  // namespace vpf::policy
