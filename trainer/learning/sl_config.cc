#include "trainer/learning/sl_config.h"

#include "pipeline/config_fields.h"
#include "pipeline/conventions.h"
#include "pipeline/errors.h"
#include "trainer/data/direction_cue.h"

namespace vpf::trainer {

// Checkpoint text order: keep it (older vpf reads any order, but diffs of checkpoints stay readable).
const std::vector<ConfigField<SlConfig>>& sl_fields() {
  using F = ConfigField<SlConfig>;
  static const std::vector<F> table = {
      {"epochs", "epochs", "N", "total epochs (paper §4: 500)", &SlConfig::epochs, 1, 1e9, nullptr, true, nullptr,
       true},
      {"checkpoint-at", "checkpoint_at", "N", "also checkpoint after N epochs (paper §4/§6: 250; 0: none)",
       &SlConfig::checkpoint_at, 0, 1e9},
      {"batch-size", "batch_size", "N", "minibatch size (paper §4: 32)", &SlConfig::batch_size, 1, 1e7},
      {"test-fraction", "test_fraction", "F", "share of samples held out for the test loss (paper §4: 0.1)",
       &SlConfig::test_fraction, 0.001, 0.5},
      {"brightness", "brightness", "F", "random brightness change of up to +-F (paper §4: 0.1)", &SlConfig::brightness,
       0, 0.9},
      {nullptr, "adam_beta1", "", "", &SlConfig::adam_beta1, 0, 1},
      {nullptr, "adam_beta2", "", "", &SlConfig::adam_beta2, 0, 1},
      {nullptr, "adam_eps", "", "", &SlConfig::adam_eps, 0, 1},
      {"seed", "seed", "N", "seed of weights, split, shuffling and augmentation [ours]", &SlConfig::seed, 0, 1.8e19,
       nullptr, true, nullptr, true},
      {nullptr, "channels_last", "", "", &SlConfig::channels_last},  // the flag is --memory-format (sl_cli.cc)
      {"precision", "precision", "auto|fp32|bf16",
       "training passes in fp32, or bf16 by CPU autocast (weights stay fp32); auto: bf16 where the CPU has native "
       "bfloat16 (AVX-512 BF16, AMX) [ours: measured, docs/benchmarks.md]",
       &SlConfig::precision, 0, 0, "auto|fp32|bf16", true, nullptr, true, "auto"},
      {nullptr, "eval_batch_size", "", "", &SlConfig::eval_batch_size, 1, 1e9},
      {nullptr, "action_frame", "", "", &SlConfig::action_frame, 0, 0, "camera|workbench"},
      {"realism", "realism", "NAME[:KEY=V,..]",
       "the --realism of the sim the data comes from, recorded in the checkpoint ('help' lists them)",
       &SlConfig::realism, 0, 0, nullptr, true, nullptr, true},
      {"direction-cue", "direction_cue", "none|previous-step",
       "also give the actor the previous step's direction (for --heading fixed: one image of a line does not say "
       "which way) [ours]",
       &SlConfig::direction_cue},
      {"cue-jitter-deg", "cue_jitter_deg", "DEG", "turn each training sample's cue by up to +-DEG [ours]",
       &SlConfig::cue_jitter_deg, 0, 90},
      {nullptr, "conventions", "", "", &SlConfig::conventions},
  };
  return table;
}

std::string to_text(const SlConfig& c) { return fields_text(sl_fields(), c, ""); }

SlConfig sl_config_from_text(const std::string& text, const std::string& where) {
  SlConfig c;
  read_fields_text(sl_fields(), text, where, "", c);  // "# ppo." lines are PPO's
  // Whatever a command line may say, a stored config names what was used.
  if (c.precision != "fp32" && c.precision != "bf16")
    throw InputError(where + ": precision must be fp32 or bf16, got '" + c.precision + "'");
  parse_cue_kind(c.direction_cue, where);
  conventions_from_text(c.conventions, where);  // throws for a malformed one
  return c;
}

}  // namespace vpf::trainer
