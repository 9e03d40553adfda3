#pragma once
// The actor's direction cue [ours] (SlConfig::direction_cue "previous-step"). With a fixed
// camera heading (--heading fixed, the paper's set-up) one image of a line does not say which
// way to travel; the previous step does. The cue is that step's unit direction in the action
// frame, so it says "which way" and not "how far": a policy cannot copy the previous step's
// length and must read the image for the rest. No previous step (step 0, or a step shorter
// than kCueMinStep_m) gives the zero cue: at a path's first waypoint the drawn line starts
// under the camera and goes one way only, so the image alone says which.
// Order and meaning are part of a checkpoint: change them and old actors see other numbers.
// Torch-free: the SL data set, the PPO rollouts and evaluation compute it the same way.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "trainer/data/expert_samples.h"

namespace vpf::trainer {

constexpr int kCueDims = 2;
using DirectionCue = std::array<float, kCueDims>;
constexpr double kCueMinStep_m = 1e-4;  // 0.1 mm: below it a step has no direction to speak of

enum class CueKind { none, previous_step };

// "none" | "previous-step"; throws InputError naming `where` otherwise.
CueKind parse_cue_kind(const std::string& name, const std::string& where);
std::string cue_kind_name(CueKind kind);
inline int64_t cue_dims(CueKind kind) { return kind == CueKind::none ? 0 : kCueDims; }

// Unit (dx, dy) of the previous step in metres, or zeros (see above).
DirectionCue direction_cue(double previous_dx_m, double previous_dy_m);

// The cue turned by `angle_rad` (counter-clockwise): SL's augmentation, so the actor learns
// to take the cue as a hint of the way and the line's tangent from the image.
DirectionCue rotated(const DirectionCue& cue, double angle_rad);

// The cue of every supervised sample, as the policy would have had it: an on-path sample at
// step s gets the direction of the expert's step s - 1 of the same episode (zeros at step 0);
// a corrective sample (sim --corrective, step ids kCorrectiveStepBase + s*K + k) gets that of
// the on-path sample s it was drawn beside. K is not sent, so it is inferred per episode from
// the highest corrective id and the episode's on-path steps; a sample whose s cannot be
// found gets the zero cue. `samples` must be in key order (ExpertCollector's).
std::vector<DirectionCue> previous_step_cues(const ExpertSamples& samples);

}  // namespace vpf::trainer
