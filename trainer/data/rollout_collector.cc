#include "trainer/data/rollout_collector.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "pipeline/demand.h"
#include "pipeline/errors.h"
#include "trainer/data/expert_samples.h"
#include "trainer/data/path_state_features.h"

namespace vpf::trainer {
namespace {

const char* reason_name(msg::EndReason r) {
  switch (r) {
    case msg::END_PATH_COMPLETE:
      return "path_complete";
    case msg::END_OFF_TRACK:
      return "off_track";
    case msg::END_STEP_LIMIT:
      return "step_limit";
    case msg::END_STOPPED:
      return "stopped";
    default:
      return "none";
  }
}

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

RolloutCollector::RolloutCollector(EnvDriver& driver, const CollectorOptions& options)
    : driver_(driver),
      options_(options),
      slots_(driver.env_ids().size()),
      episodes_started_(options.episodes_done),
      episodes_done_(options.episodes_done) {}

int64_t RolloutCollector::in_flight() const {
  int64_t n = 0;
  for (const Slot& s : slots_) n += s.in_flight;
  return n;
}

ResetSpec RolloutCollector::next_reset() const {
  ResetSpec spec = options_.reset;
  // [ours] both directions of the path, alternating per episode, like the paper's tests.
  spec.direction = options_.direction != 0 ? options_.direction : (episodes_started_ % 2 == 0 ? +1 : -1);
  spec.seed = options_.reset.seed + static_cast<uint64_t>(episodes_started_);
  return spec;
}

void RolloutCollector::start_episode(size_t i) {
  Slot& s = slots_[i];
  s.reset_spec = next_reset();
  driver_.reset(i, s.reset_spec);
  s.reset_pending = true;
  s.running = s.has_obs = s.in_flight = false;
  s.sent_at = s.waiting_since = Clock::now();
  ++episodes_started_;
}

void RolloutCollector::on_observation(size_t i, const msg::Observation& o, RolloutBuffer& buffer) {
  Slot& s = slots_[i];
  const uint32_t episode = o.key().episode(), step = o.key().step();
  const bool newer = !s.known || episode > s.episode;
  if (s.lost) {  // only the answer to a probe takes a lost env back
    // Not a late sample of the episode it was lost in (a partition that healed), unless
    // vpf/episode shows that the probe's episode began (a restarted env numbers from 0).
    const bool maybe_old = s.had_episode_when_lost && episode == s.episode_when_lost && !driver_.reset_begun(i);
    if (!(s.reset_pending && step == 0) || maybe_old) {
      ++stale_;
      return;
    }
    s.lost = false;
    ++episodes_started_;  // the probe's episode now counts
    notice("env " + std::to_string(driver_.env_ids()[i]) + " is back (episode " + std::to_string(episode) + ")");
  }
  if (newer && step == 0 && (s.reset_pending || s.running)) {
    // A new episode of this env (our reset, or a resent one that restarted it).
    if (s.in_flight) ++stale_;  // its action belongs to the episode the env abandoned
    const int64_t last = buffer.last_of_env(static_cast<uint32_t>(i));
    if (s.running && last >= 0 && buffer.ends()[last] == StepEnd::none)
      buffer.set_bootstrap(last, buffer.values()[last]);  // cut off by the env: V(next) ~ V(last)
    s.known = s.running = true;
    s.reset_pending = s.in_flight = false;
    s.episode = episode;
    s.ep_return = s.ep_env_return = s.distance_sum = 0;
    s.ep_steps = 0;
    s.cue = {0.0f, 0.0f};
  } else if (!(s.running && episode == s.episode && !s.has_obs && step == s.obs_step + 1)) {
    ++stale_;
    return;
  }
  s.has_obs = true;
  s.obs_step = step;
  s.obs_pixels.assign(o.pixels().begin(), o.pixels().end());
  s.waiting_since = Clock::now();
}

void RolloutCollector::on_path_state(size_t i, const msg::PathState& p) {
  Slot& s = slots_[i];
  s.state = path_state_features(p);
  s.has_state = true;
  s.state_episode = p.key().episode();
  s.state_step = p.key().step();
}

bool RolloutCollector::observation_ready(const Slot& s) const {
  return s.has_obs &&
         (!options_.path_state || (s.has_state && s.state_episode == s.episode && s.state_step == s.obs_step));
}

void RolloutCollector::on_result(size_t i, const msg::StepResult& r, RolloutBuffer& buffer,
                                 const std::function<void(const EpisodeRecord&)>& on_episode) {
  Slot& s = slots_[i];
  if (!s.in_flight || r.key().episode() != s.episode || r.key().step() != s.transition.step) {
    ++stale_;
    return;
  }
  const bool completion_bootstraps = r.reason() == msg::END_PATH_COMPLETE && !options_.completion_terminal;
  const StepEnd end = r.done() && !completion_bootstraps ? StepEnd::terminal
                      : r.done() || r.truncated()        ? StepEnd::truncated
                                                         : StepEnd::none;
  const double reward = learner_reward(options_.reward, r.reward(), r.distance_m());
  buffer.add(s.transition, s.act_pixels.data(), static_cast<float>(reward), static_cast<float>(r.distance_m()), end);
  // Truncated: the env sends no observation after the last step, so V(s_T) is
  // estimated by V(s_{T-1}) [ours]; terminal (off track, or complete) bootstraps with 0.
  if (end == StepEnd::truncated) buffer.set_bootstrap(buffer.size() - 1, s.transition.value);
  s.in_flight = false;
  s.waiting_since = Clock::now();
  s.ep_return += reward;
  s.ep_env_return += r.reward();
  s.distance_sum += r.distance_m();
  ++s.ep_steps;
  ++env_steps_;
  if (end == StepEnd::none) return;
  EpisodeRecord record;
  record.ppo_episode = episodes_done_++;
  record.env_id = driver_.env_ids()[i];
  record.env_episode = s.episode;
  record.steps = s.ep_steps;
  record.total_return = s.ep_return;
  record.env_return = s.ep_env_return;
  record.mean_distance_m = s.distance_sum / s.ep_steps;
  record.end_reason = reason_name(r.reason());
  s.running = s.has_obs = false;
  if (on_episode) on_episode(record);
}

void RolloutCollector::act(RolloutBuffer& buffer, const PolicyFn& policy) {
  int64_t room = buffer.capacity() - buffer.size() - in_flight();
  std::vector<size_t> ready;
  for (size_t i = 0; i < slots_.size() && room > 0; ++i)
    if (slots_[i].running && observation_ready(slots_[i]) && !slots_[i].in_flight) {
      ready.push_back(i);
      --room;
    }
  if (ready.empty()) return;
  // One batched inference over every env waiting (batched across envs).
  batch_pixels_.resize(ready.size() * kImageBytes);
  batch_states_.resize(ready.size());
  batch_cues_.resize(ready.size());
  for (size_t k = 0; k < ready.size(); ++k) {
    std::memcpy(batch_pixels_.data() + k * kImageBytes, slots_[ready[k]].obs_pixels.data(), kImageBytes);
    batch_states_[k] = slots_[ready[k]].state;
    batch_cues_[k] = slots_[ready[k]].cue;
  }
  const std::vector<PolicyStep> steps =
      policy(batch_pixels_.data(), batch_cues_.data(), batch_states_.data(), static_cast<int64_t>(ready.size()));
  VPF_DEMAND(steps.size() == ready.size(), "the policy answers one step per ready env");
  for (size_t k = 0; k < ready.size(); ++k) {
    Slot& s = slots_[ready[k]];
    const PolicyStep& p = steps[k];
    s.transition = {static_cast<uint32_t>(ready[k]),
                    s.episode,
                    s.obs_step,
                    p.action,
                    p.mean,
                    p.log_prob,
                    p.value,
                    batch_states_[k],
                    batch_cues_[k]};
    s.cue = direction_cue(p.action_m[0], p.action_m[1]);
    s.act_pixels.swap(s.obs_pixels);
    s.has_obs = false;
    s.in_flight = true;
    s.action.dx_m(p.action_m[0]);
    s.action.dy_m(p.action_m[1]);
    s.action.dyaw_rad(0);
    s.action.log_prob(p.log_prob);
    s.action.value(p.value);
    s.action.key().env_id(driver_.env_ids()[ready[k]]);
    s.action.key().episode(s.episode);
    s.action.key().step(s.obs_step);
    s.action.frame(options_.frame);
    s.action.source(msg::SOURCE_EXPLORE);
    driver_.send(s.action);
    s.sent_at = s.waiting_since = Clock::now();
  }
}

void RolloutCollector::check_silence(RolloutBuffer& buffer) {
  const auto now = Clock::now();
  std::string stateless;
  std::vector<size_t> silent;
  bool others_answer = false;  // an env that answered before and is not silent
  // Envs waited on, never heard from, not yet past their timeout: when none answers at all, the
  // error names them too (their clocks started a moment apart; under load one crosses first).
  std::vector<size_t> unheard;
  for (size_t i = 0; i < slots_.size(); ++i) {
    Slot& s = slots_[i];
    if (s.lost) continue;  // probed, not waited on
    const bool no_state = s.running && s.has_obs && !observation_ready(s);
    if (no_state && seconds(now - s.waiting_since) >= options_.wait_timeout_s)
      stateless += (stateless.empty() ? "" : ", ") + std::to_string(driver_.env_ids()[i]);
    const bool waiting = s.reset_pending || s.in_flight || (s.running && !s.has_obs);
    if (!waiting) {
      others_answer = others_answer || (s.running && s.has_obs);
      continue;
    }
    if ((s.reset_pending || s.in_flight) && seconds(now - s.sent_at) >= options_.resend_s) {
      if (s.reset_pending && !driver_.reset_begun(i))
        driver_.reset(i, s.reset_spec);  // not one begun
      else if (!s.reset_pending)
        driver_.send(s.action);
      s.sent_at = now;
    }
    if (seconds(now - s.waiting_since) >= options_.wait_timeout_s)
      silent.push_back(i);
    else if (s.known)
      others_answer = true;  // still within its time, and heard from before
    else
      unheard.push_back(i);  // never heard from: no evidence that the envs are there
  }
  if (!stateless.empty())
    throw InputError("env id(s) " + stateless + " on DDS domain " + std::to_string(driver_.domain_id()) +
                     " send observations but no vpf/path_state within " +
                     std::to_string(static_cast<int>(options_.wait_timeout_s)) +
                     " s: --critic-input image+state needs envs that publish it (vpf sim --mode env does; "
                     "vpf gateway only when it knows the path: env.path or the reset's), or use --critic-input image");
  if (silent.empty()) return;
  if (others_answer) {
    for (size_t i : silent) lose(i, buffer);
    return;
  }
  silent.insert(silent.end(), unheard.begin(), unheard.end());
  std::sort(silent.begin(), silent.end());
  std::string ids;
  for (size_t i : silent) ids += (ids.empty() ? "" : ", ") + std::to_string(driver_.env_ids()[i]);
  throw InputError("no answer from env id(s) " + ids + " on DDS domain " + std::to_string(driver_.domain_id()) +
                   " within " + std::to_string(static_cast<int>(options_.wait_timeout_s)) +
                   " s (is `vpf sim --mode env --env-id K --domain " + std::to_string(driver_.domain_id()) +
                   "` running for each?)");
}

void RolloutCollector::lose(size_t i, RolloutBuffer& buffer) {
  Slot& s = slots_[i];
  const int64_t dropped = buffer.drop_open_episode(static_cast<uint32_t>(i));
  if (s.running || s.reset_pending) --episodes_started_;  // that episode will not end: another env runs it
  s.had_episode_when_lost = s.known;
  s.episode_when_lost = s.episode;
  s.lost = true;
  s.known = s.running = s.reset_pending = s.in_flight = s.has_obs = s.has_state = false;
  s.sent_at = Clock::now() - std::chrono::hours(1);  // probe at once
  driver_.forget(i);                                 // a restarted env numbers its episodes from 0 again
  ++envs_lost_;
  dropped_steps_ += static_cast<uint64_t>(dropped);
  notice("env " + std::to_string(driver_.env_ids()[i]) + " lost (silent " +
         std::to_string(static_cast<int>(options_.wait_timeout_s)) + " s while others answered): its unfinished " +
         "episode's " + std::to_string(dropped) + " stored step(s) dropped; going on with the others, and taking it " +
         "back when it answers a reset");
}

// A lost env gets a reset every probe_s (while the budget lasts): the first observation
// of one of them takes it back.
void RolloutCollector::probe_lost_envs() {
  if (episodes_started_ >= options_.episode_budget) return;
  const auto now = Clock::now();
  for (size_t i = 0; i < slots_.size(); ++i) {
    Slot& s = slots_[i];
    if (!s.lost || seconds(now - s.sent_at) < options_.probe_s) continue;
    if (s.reset_pending && driver_.reset_begun(i)) continue;  // it is starting (a gateway drives to the start)
    s.reset_spec = next_reset();
    driver_.reset(i, s.reset_spec);
    s.reset_pending = true;
    s.sent_at = now;
  }
}

void RolloutCollector::notice(const std::string& text) const {
  if (options_.on_notice)
    options_.on_notice(text);
  else
    std::fprintf(stderr, "vpf train: %s\n", text.c_str());
}

void RolloutCollector::fill(RolloutBuffer& buffer, const PolicyFn& policy, const ValueFn& value,
                            const std::function<void(const EpisodeRecord&)>& on_episode,
                            const std::function<bool()>& should_stop) {
  const auto on_obs = [&](size_t i, const msg::Observation& o) { on_observation(i, o, buffer); };
  const auto on_res = [&](size_t i, const msg::StepResult& r) { on_result(i, r, buffer, on_episode); };
  const auto on_state = [&](size_t i, const msg::PathState& p) { on_path_state(i, p); };
  // The update between two fills takes minutes: what waits in the readers since then
  // is not silence, so the clocks restart here (and nothing is resent before a poll).
  for (Slot& s : slots_) s.sent_at = s.waiting_since = Clock::now();
  while (!(should_stop && should_stop())) {
    for (size_t i = 0; i < slots_.size(); ++i)  // an env whose episode ended is reset at once
      if (!slots_[i].lost && !slots_[i].running && !slots_[i].reset_pending &&
          episodes_started_ < options_.episode_budget)
        start_episode(i);
    probe_lost_envs();
    if (buffer.size() == buffer.capacity()) break;
    bool busy = false;
    for (const Slot& s : slots_) busy = busy || (!s.lost && (s.running || s.reset_pending));
    if (!busy) break;  // budget spent, every env idle
    driver_.poll(on_obs, on_res, std::chrono::milliseconds(5), on_state);
    act(buffer, policy);
    check_silence(buffer);
  }
  bootstrap(buffer, value);
}

void RolloutCollector::bootstrap(RolloutBuffer& buffer, const ValueFn& value) {
  // Every env whose last stored step goes on needs V(next observation): wait for it.
  const auto needs = [&](size_t i) {
    const int64_t last = buffer.last_of_env(static_cast<uint32_t>(i));
    return last >= 0 && buffer.ends()[last] == StepEnd::none && slots_[i].running &&
           buffer.episodes()[last] == slots_[i].episode;
  };
  const auto on_obs = [&](size_t i, const msg::Observation& o) { on_observation(i, o, buffer); };
  const auto on_res = [&](size_t, const msg::StepResult&) { ++stale_; };
  const auto on_state = [&](size_t i, const msg::PathState& p) { on_path_state(i, p); };
  for (;;) {
    bool waiting = false;
    for (size_t i = 0; i < slots_.size(); ++i) waiting = waiting || (needs(i) && !observation_ready(slots_[i]));
    if (!waiting) break;
    driver_.poll(on_obs, on_res, std::chrono::milliseconds(5), on_state);
    check_silence(buffer);
  }
  std::vector<size_t> envs;
  for (size_t i = 0; i < slots_.size(); ++i)
    if (needs(i)) envs.push_back(i);
  if (envs.empty()) return;
  batch_pixels_.resize(envs.size() * kImageBytes);
  batch_states_.resize(envs.size());
  for (size_t k = 0; k < envs.size(); ++k) {
    std::memcpy(batch_pixels_.data() + k * kImageBytes, slots_[envs[k]].obs_pixels.data(), kImageBytes);
    batch_states_[k] = slots_[envs[k]].state;
  }
  const std::vector<float> v = value(batch_pixels_.data(), batch_states_.data(), static_cast<int64_t>(envs.size()));
  for (size_t k = 0; k < envs.size(); ++k)
    buffer.set_bootstrap(buffer.last_of_env(static_cast<uint32_t>(envs[k])), v[k]);
}

}  // namespace vpf::trainer
