#pragma once
// Supervised learning (paper §4): every hyper-parameter a field with its default and
// source. Printed at start and stored, as text, in every checkpoint (to_text /
// sl_config_from_text), so a policy is later run with the action frame it learnt.

#include <cstdint>
#include <string>

#include "pipeline/config_fields.h"
#include "trainer/data/direction_cue.h"

namespace vpf::trainer {

struct SlConfig {
  int64_t epochs = 500;         // paper §4: 500 epochs
  int64_t checkpoint_at = 250;  // paper §4/§6: epochs 0-249 saved as a checkpoint (0: none)
  int64_t batch_size = 32;      // paper §4
  double test_fraction = 0.1;   // paper §4: 90 % train, 10 % test
  double brightness = 0.1;      // paper §4: random brightness change of up to +-10 %
  // paper §4: Adam, learning rate by epoch (learning/lr_schedule.h). Betas and epsilon are
  // not given [ours]: PyTorch's defaults.
  double adam_beta1 = 0.9, adam_beta2 = 0.999, adam_eps = 1e-8;
  uint64_t seed = 1;          // [ours] initial weights, split, shuffling, augmentation
  bool channels_last = true;  // [ours] measured faster here (bench/trainer_sl_throughput.cc)
  // [ours] "fp32" or "bf16" (CPU autocast for the training passes, nets/precision.h); the
  // checkpoint's weights are fp32 either way. Older checkpoints: fp32.
  std::string precision = "fp32";
  int64_t eval_batch_size = 256;  // [ours] test-set evaluation only; does not change results
  // The frame of the expert actions learnt ("camera" or "workbench", from vpf/action):
  // the policy must later be run with the same --action-frame.
  std::string action_frame = "camera";
  // The --realism profile of the cell the data came from (vpf sim --realism help) [ours]:
  // recorded so a policy's provenance says which simulation it learnt in.
  std::string realism = "ideal";
  // [ours] The actor's direction cue (data/direction_cue.h): "none" (paper Table I) or
  // "previous-step", for the paper's fixed camera heading. Older checkpoints: none.
  std::string direction_cue = "none";
  // The conventions of the envs the data came from (pipeline/conventions.h text, from their
  // vpf/env_info); empty: unknown (data without env_info, or a checkpoint older than that).
  std::string conventions;
  // [ours] SL augmentation of the cue: each sample's turned by U(-J, J) degrees per epoch.
  double cue_jitter_deg = 30;
};

// The actor's cue input (0: Table I's image alone).
inline int64_t actor_cue_dims(const SlConfig& c) { return cue_dims(parse_cue_kind(c.direction_cue, "config")); }

// The fields with their flags, checkpoint keys, help and valid values (pipeline/config_fields.h):
// `vpf train sl`'s options and the checkpoint text both come from it.
const std::vector<ConfigField<SlConfig>>& sl_fields();
std::string to_text(const SlConfig& config);  // "key = value" lines
// Throws InputError naming `where` and the line for unknown keys or bad values.
SlConfig sl_config_from_text(const std::string& text, const std::string& where);

}  // namespace vpf::trainer
