#include "env_server/env_server.h"

#include <cmath>
#include <cstdio>

#include "pipeline/clock.h"
#include "pipeline/errors.h"
#include "pipeline/message_names.h"

namespace vpf::env {

EnvServer::EnvServer(const EnvServerOptions& options, Participant& participant, EnvBackend& backend)
    : options_(options),
      backend_(backend),
      observations_(participant),
      step_results_(participant),
      path_states_(participant),
      episodes_(participant),
      env_info_(participant),
      actions_(participant),
      commands_(participant),
      observation_(std::make_unique<msg::Observation>()) {
  publish_env_info();
}

EnvServer::~EnvServer() = default;

bool EnvServer::for_me(std::uint32_t env_id) const { return env_id == options_.env_id || env_id == msg::ALL_ENVS; }

msg::StepKey EnvServer::key() const {
  msg::StepKey k;
  k.env_id(options_.env_id);
  k.episode(episode_);
  k.step(step_);
  return k;
}

void EnvServer::poll() {
  handle_commands(phase_ == Phase::kIdle ? options_.idle_wait : std::chrono::nanoseconds(0));
  // Actions are taken in every phase (those not awaited are dropped): every env reads every
  // env's actions, and a reader that stops taking fills up and blocks the trainer's writer.
  handle_actions(phase_ == Phase::kAwaitAction ? options_.action_wait : std::chrono::nanoseconds(0));
  advance();
}

void EnvServer::handle_commands(std::chrono::nanoseconds timeout) {
  commands_.take_each(
      [&](const Sample<msg::EnvCommand>& s) {
        const msg::EnvCommand& c = s.data;
        if (!for_me(c.env_id())) return;
        if (c.kind() == msg::COMMAND_CLOSE) {
          closed_ = true;
          return;
        }
        if (running()) end_episode(msg::END_STOPPED);  // a reset ends the running episode, accepted or not
        try {
          check_policy_conventions(c.policy_conventions());
        } catch (const std::exception& e) {
          refuse(e.what());
          return;
        }
        begin({c.path(), c.direction() < 0 ? -1 : +1, c.seed(), c.max_steps()}, c.mode());
      },
      timeout);
}

// A reset from a policy trained under other conventions is refused (one line).
void EnvServer::check_policy_conventions(const std::string& text) const {
  if (text.empty()) return;
  const std::string mismatch =
      convention_mismatch(conventions_from_text(text, "vpf/env_command"), backend_.conventions());
  if (!mismatch.empty())
    throw InputError("the policy's conventions differ from " + backend_.conventions_owner() + "'s: " + mismatch);
}

bool EnvServer::begin(const EpisodeRequest& request, msg::EpisodeMode mode) {
  if (running()) end_episode(msg::END_STOPPED);
  try {
    start_ = backend_.begin(request);
  } catch (const std::exception& e) {
    refuse(e.what());  // a bad reset must not end the environment
    return false;
  }
  if (!refused_.empty()) {  // an accepted reset clears the last refusal
    refused_.clear();
    publish_env_info();
  }
  seed_ = request.seed;
  mode_ = mode;
  episode_ = next_episode_++;
  step_ = 0;
  total_reward_ = distance_sum_m_ = 0;
  episode_start_ns_ = steady_clock_ns();
  ++counters_.episodes;
  episodes_.write(episode_message(msg::EPISODE_BEGIN));
  phase_ = Phase::kObserving;
  advance();
  return true;
}

void EnvServer::refuse(const std::string& why) {
  ++counters_.refused_resets;
  std::fprintf(stderr, "%s: reset refused: %s\n", backend_.log_prefix().c_str(), why.c_str());
  refused_ = why;
  publish_env_info();
}

void EnvServer::publish_env_info() {
  msg::EnvInfo info;
  info.env_id(options_.env_id);
  info.kind(backend_.kind());
  fill_env_info(backend_.conventions(), info);
  info.refused(refused_);
  env_info_.write(info);
}

void EnvServer::handle_actions(std::chrono::nanoseconds timeout) {
  actions_.take_each(
      [&](const Sample<msg::Action>& s) {
        const msg::Action& a = s.data;
        if (phase_ != Phase::kAwaitAction || !for_me(a.key().env_id())) return;
        if (a.key().episode() != episode_ || a.key().step() != step_) {
          ++counters_.stale_actions;  // an answer to an older observation: ignore it
          return;
        }
        if (!std::isfinite(a.dx_m()) || !std::isfinite(a.dy_m()) || !std::isfinite(a.dyaw_rad())) {
          if (counters_.invalid_actions++ == 0)
            std::fprintf(stderr, "%s: ignoring an action with non-finite values (episode %u step %u)\n",
                         backend_.log_prefix().c_str(), episode_, step_);
          return;
        }
        backend_.start_step(a);
        phase_ = Phase::kStepping;
      },
      timeout);
}

// A simulation steps and renders at once, so one poll carries an action through to the
// next observation; a robot answers "not yet" and the next poll goes on.
void EnvServer::advance() {
  for (;;) {
    if (phase_ == Phase::kStepping && try_finish_step()) continue;
    if (phase_ == Phase::kObserving && try_observe()) continue;
    return;
  }
}

bool EnvServer::try_observe() {
  const msg::StepKey k = key();
  path_state_.reset();
  const Readiness r = backend_.observe(k, *observation_, path_state_);
  if (r == Readiness::kNotYet) return false;
  if (r == Readiness::kFailed) {
    std::fprintf(stderr, "%s: error: %s: episode %u ends as stopped\n", backend_.log_prefix().c_str(),
                 backend_.failure().c_str(), episode_);
    end_episode(msg::END_STOPPED);
    return false;
  }
  // The path state first, so a trainer that waits for both usually has it with the image.
  if (path_state_) {
    path_state_->key(k);
    path_states_.write(*path_state_);
  }
  observation_->key(k);
  observations_.write(*observation_);
  phase_ = Phase::kAwaitAction;
  return true;
}

bool EnvServer::try_finish_step() {
  const std::optional<StepReport> report = backend_.finish_step();
  if (!report) return false;
  const task::StepOutcome& o = report->outcome;
  msg::StepResult r;
  r.key(key());
  r.stamp_ns(report->stamp_ns);
  r.reward(o.reward);
  r.distance_m(o.distance_m);
  r.progress(o.progress);
  r.tcp(report->tcp);
  r.reason(o.reason);
  r.done(o.reason == msg::END_PATH_COMPLETE || o.reason == msg::END_OFF_TRACK);
  r.truncated(o.reason == msg::END_STEP_LIMIT);
  step_results_.write(r);
  total_reward_ += o.reward;
  distance_sum_m_ += o.distance_m;
  ++counters_.steps;
  ++step_;
  if (o.ended()) {
    end_episode(o.reason);
    return false;
  }
  phase_ = Phase::kObserving;
  return true;
}

msg::Episode EnvServer::episode_message(msg::EpisodeEvent event) const {
  msg::Episode e;
  e.env_id(options_.env_id);
  e.episode(episode_);
  e.event(event);
  e.mode(mode_);
  e.path_name(start_.path_name);
  e.direction(start_.direction);
  e.seed(seed_);
  return e;
}

void EnvServer::end_episode(msg::EndReason reason) {
  backend_.end(reason);
  const EpisodeMeasures m = backend_.measures();
  msg::Episode e = episode_message(msg::EPISODE_END);
  e.steps(step_);
  e.total_reward(total_reward_);
  e.mean_distance_m(step_ > 0 ? distance_sum_m_ / step_ : std::nan(""));  // no step: nothing measured
  e.energy_j(m.energy_j);
  e.duration_s(m.duration_s);
  e.reason(reason);
  episodes_.write(e);
  if (!options_.log_episodes) {
  } else if (step_ == 0) {
    std::fprintf(stderr, "%s: episode %u ended (%s) before its first step\n", backend_.log_prefix().c_str(), episode_,
                 end_reason_name(reason));
  } else {
    std::fprintf(stderr, "%s: episode %u ended (%s) after %u steps: mean distance %.2f mm, reward %.0f (%.1f s wall)\n",
                 backend_.log_prefix().c_str(), episode_, end_reason_name(reason), step_, e.mean_distance_m() * 1e3,
                 total_reward_, (steady_clock_ns() - episode_start_ns_) * 1e-9);
  }
  phase_ = Phase::kIdle;
}

void EnvServer::stop_episode() {
  if (running()) end_episode(msg::END_STOPPED);
}

bool EnvServer::flush(std::chrono::milliseconds timeout) {
  bool all = observations_.wait_acknowledged(timeout);
  all &= step_results_.wait_acknowledged(timeout);
  all &= path_states_.wait_acknowledged(timeout);
  all &= episodes_.wait_acknowledged(timeout);
  all &= env_info_.wait_acknowledged(timeout);
  return all;
}

}  // namespace vpf::env
