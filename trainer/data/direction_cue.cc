#include "trainer/data/direction_cue.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "pipeline/errors.h"
#include "pipeline/step_ids.h"

namespace vpf::trainer {

CueKind parse_cue_kind(const std::string& name, const std::string& where) {
  if (name == "none") return CueKind::none;
  if (name == "previous-step") return CueKind::previous_step;
  throw InputError(where + ": direction cue must be none or previous-step, got '" + name + "'");
}

std::string cue_kind_name(CueKind kind) { return kind == CueKind::none ? "none" : "previous-step"; }

DirectionCue direction_cue(double previous_dx_m, double previous_dy_m) {
  const double length_m = std::hypot(previous_dx_m, previous_dy_m);
  if (!(length_m >= kCueMinStep_m)) return {0.0f, 0.0f};  // also NaN
  return {static_cast<float>(previous_dx_m / length_m), static_cast<float>(previous_dy_m / length_m)};
}

DirectionCue rotated(const DirectionCue& cue, double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return {static_cast<float>(c * cue[0] - s * cue[1]), static_cast<float>(s * cue[0] + c * cue[1])};
}

std::vector<DirectionCue> previous_step_cues(const ExpertSamples& samples) {
  using Episode = std::pair<uint32_t, uint32_t>;  // (env id, episode)
  // Per episode: the expert's on-path step by step id, and the highest corrective id.
  std::map<Episode, std::map<uint32_t, std::array<double, 2>>> on_path;
  std::map<Episode, uint32_t> last_corrective;
  for (size_t i = 0; i < samples.size(); ++i) {
    const StepId& id = samples.keys[i];
    const Episode episode{id.env_id, id.episode};
    if (id.step < kCorrectiveStepBase)
      on_path[episode][id.step] = samples.action_m[i];
    else
      last_corrective[episode] = std::max(last_corrective[episode], id.step - kCorrectiveStepBase);
  }
  const auto cue_before = [&](const Episode& episode, uint32_t step) -> DirectionCue {
    if (step == 0) return {0.0f, 0.0f};
    const auto& steps = on_path[episode];
    const auto previous = steps.find(step - 1);
    if (previous == steps.end()) return {0.0f, 0.0f};
    return direction_cue(previous->second[0], previous->second[1]);
  };
  // K of an episode: its corrective ids over its on-path steps, rounded up (0: none to go by).
  const auto corrective_per_step = [&](const Episode& episode) -> uint32_t {
    const auto& steps = on_path[episode];
    const uint32_t step_count = steps.empty() ? 0 : steps.rbegin()->first + 1;
    return step_count ? (last_corrective[episode] + step_count) / step_count : 0;
  };
  std::vector<DirectionCue> cues;
  cues.reserve(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    const StepId& id = samples.keys[i];
    const Episode episode{id.env_id, id.episode};
    if (id.step < kCorrectiveStepBase) {
      cues.push_back(cue_before(episode, id.step));
      continue;
    }
    const uint32_t per_step = corrective_per_step(episode);
    if (per_step == 0) {
      cues.push_back({0.0f, 0.0f});
      continue;
    }
    cues.push_back(cue_before(episode, (id.step - kCorrectiveStepBase) / per_step));
  }
  return cues;
}

}  // namespace vpf::trainer
