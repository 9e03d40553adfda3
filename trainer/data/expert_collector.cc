#include "trainer/data/expert_collector.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <set>

#include "pipeline/conventions.h"
#include "pipeline/errors.h"
#include "pipeline/reader.h"
#include "pipeline/step_ids.h"
#include "pipeline/stop.h"

namespace vpf::trainer {
namespace {

using Clock = std::chrono::steady_clock;

StepId id_of(const msg::StepKey& key) { return {key.env_id(), key.episode(), key.step()}; }

const char* frame_name(msg::ActionFrame frame) { return frame == msg::FRAME_CAMERA ? "camera" : "workbench"; }

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Sorts the collected pairs by key: the data set (and so the seeded split) does not
// depend on how the three topics interleaved on the way.
void sort_by_key(ExpertSamples& s) {
  std::vector<size_t> order(s.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return s.keys[a] < s.keys[b]; });
  ExpertSamples sorted;
  sorted.action_frame = s.action_frame;
  sorted.pixels.resize(s.pixels.size());
  for (size_t i = 0; i < order.size(); ++i) {
    std::memcpy(sorted.pixels.data() + i * kImageBytes, s.pixels.data() + order[i] * kImageBytes, kImageBytes);
    sorted.action_m.push_back(s.action_m[order[i]]);
    sorted.keys.push_back(s.keys[order[i]]);
  }
  s = std::move(sorted);
}

}  // namespace

struct ExpertCollector::Readers {
  explicit Readers(Participant& p) : observations(p), actions(p), episodes(p), env_infos(p) {}
  Reader<msg::Observation> observations;
  Reader<msg::Action> actions;
  Reader<msg::Episode> episodes;
  Reader<msg::EnvInfo> env_infos;
};

ExpertCollector::ExpertCollector(Participant& participant, const CollectOptions& options)
    : options_(options), readers_(std::make_unique<Readers>(participant)) {}

ExpertCollector::~ExpertCollector() = default;

ExpertSamples ExpertCollector::collect() {
  ExpertSamples out;
  const auto start = Clock::now();
  auto last_data = start, last_progress = start;
  bool any_data = false;
  while (!stop_requested()) {
    size_t got = readers_->observations.take_each(
        [&](const Sample<msg::Observation>& s) {
          ++stats_.observations;
          pending_pixels_[id_of(s.data.key())].assign(s.data.pixels().begin(), s.data.pixels().end());
        },
        std::chrono::milliseconds(20));
    got += readers_->actions.take_each(
        [&](const Sample<msg::Action>& s) {
          if (s.data.source() != msg::SOURCE_EXPERT) {
            ++stats_.non_expert_actions;
            return;
          }
          ++stats_.actions;
          const StepId id = id_of(s.data.key());
          const char* frame = frame_name(s.data.frame());
          if (out.action_frame.empty()) out.action_frame = frame;
          if (out.action_frame != frame)
            throw InputError("vpf/action: expert actions in two frames (" + out.action_frame + ", then " + frame +
                             " at env " + std::to_string(id.env_id) + " episode " + std::to_string(id.episode) +
                             " step " + std::to_string(id.step) + "): collect one frame per data set");
          pending_actions_[id] = {s.data.dx_m(), s.data.dy_m()};
        },
        std::chrono::nanoseconds(0));
    got += readers_->episodes.take_each(
        [&](const Sample<msg::Episode>& s) {
          if (s.data.event() != msg::EPISODE_END || s.data.mode() != msg::MODE_COLLECT) return;
          ended_steps_[{s.data.env_id(), s.data.episode()}] = s.data.steps();
        },
        std::chrono::nanoseconds(0));
    readers_->env_infos.take_each(
        [&](const Sample<msg::EnvInfo>& s) { env_conventions_[s.data.env_id()] = to_text(conventions_of(s.data)); },
        std::chrono::nanoseconds(0));
    pair_ready(out);
    stats_.episodes_ended = static_cast<uint32_t>(ended_steps_.size());
    stats_.episodes_complete = complete_episodes();
    if (got > 0) {
      any_data = true;
      last_data = Clock::now();
    }
    if (!options_.quiet && seconds_since(last_progress) >= 1.0) {
      last_progress = Clock::now();
      std::fprintf(stderr, "vpf train sl: collecting: %zu pairs, %u episode(s) ended (%u complete), %.0f s\n",
                   out.size(), stats_.episodes_ended, stats_.episodes_complete, seconds_since(start));
    }
    if (options_.max_samples && out.size() >= options_.max_samples) {
      stats_.stop_reason = "sample limit";
      break;
    }
    if (options_.episodes && stats_.episodes_complete >= options_.episodes) {
      stats_.stop_reason = "episodes";
      break;
    }
    if (any_data && seconds_since(last_data) >= options_.idle_timeout_s) {
      stats_.stop_reason = "idle timeout";
      break;
    }
    if (!any_data && seconds_since(start) >= options_.wait_timeout_s)
      throw InputError("no expert data on vpf/observation + vpf/action within " +
                       std::to_string(static_cast<int>(options_.wait_timeout_s)) +
                       " s (is `vpf sim --mode expert` or `vpf replay` running on this domain?)");
  }
  if (stats_.stop_reason.empty()) stats_.stop_reason = "stopped";
  if (options_.max_samples && out.size() > options_.max_samples) {
    out.pixels.resize(options_.max_samples * kImageBytes);
    out.action_m.resize(options_.max_samples);
    out.keys.resize(options_.max_samples);
  }
  stats_.unpaired = pending_pixels_.size() + pending_actions_.size();
  stats_.wall_s = seconds_since(start);
  sort_by_key(out);
  out.conventions = data_conventions(out);
  return out;
}

void ExpertCollector::pair_ready(ExpertSamples& out) {
  for (auto it = pending_actions_.begin(); it != pending_actions_.end();) {
    const auto obs = pending_pixels_.find(it->first);
    if (obs == pending_pixels_.end()) {
      ++it;
      continue;
    }
    out.pixels.insert(out.pixels.end(), obs->second.begin(), obs->second.end());
    out.action_m.push_back(it->second);
    out.keys.push_back(it->first);
    // Corrective samples (sim --corrective) come before their step's on-path sample, so
    // counting on-path pairs alone still means "every sample of the episode is in".
    if (it->first.step < kCorrectiveStepBase) paired_steps_[{it->first.env_id, it->first.episode}] += 1;
    pending_pixels_.erase(obs);
    it = pending_actions_.erase(it);
  }
}

std::string ExpertCollector::data_conventions(const ExpertSamples& samples) const {
  std::string found;
  uint32_t found_env = 0;
  std::set<uint32_t> env_ids;
  for (const StepId& id : samples.keys) env_ids.insert(id.env_id);
  for (const uint32_t env_id : env_ids) {
    const auto it = env_conventions_.find(env_id);
    if (it == env_conventions_.end()) continue;  // an env (or a recording) without vpf/env_info
    if (!found.empty() && it->second != found)
      throw InputError("vpf/env_info: the expert data comes from envs under different conventions (env " +
                       std::to_string(found_env) + ": " + found + "; env " + std::to_string(env_id) + ": " +
                       it->second + "): collect one set of conventions per data set");
    found = it->second;
    found_env = env_id;
  }
  return found;
}

uint32_t ExpertCollector::complete_episodes() const {
  uint32_t complete = 0;
  for (const auto& [episode, steps] : ended_steps_) {
    const auto paired = paired_steps_.find(episode);
    if (paired != paired_steps_.end() && paired->second >= steps) ++complete;
  }
  return complete;
}

}  // namespace vpf::trainer
