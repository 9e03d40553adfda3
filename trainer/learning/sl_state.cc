#include "trainer/learning/sl_state.h"

#include <torch/utils.h>

#include "trainer/learning/checkpoint.h"
#include "trainer/learning/lr_schedule.h"
#include "trainer/nets/image_input.h"

namespace vpf::trainer {

SlState::SlState(const SlConfig& c, const OutputScaling& s) : config(c), scaling(s), actor(nullptr) {
  torch::manual_seed(config.seed);
  actor = Actor(actor_cue_dims(config));
  set_channels_last(*actor, config.channels_last);
  torch::optim::AdamOptions options(sl_learning_rate(0));
  options.betas({config.adam_beta1, config.adam_beta2}).eps(config.adam_eps);
  optimizer = std::make_unique<torch::optim::Adam>(actor->parameters(), options);
}

void save_sl_checkpoint(const std::string& file, SlState& state) {
  CheckpointInfo info;
  info.epoch = state.epochs_done;
  info.seed = state.config.seed;
  info.config_text = to_text(state.config);
  info.scaling = state.scaling;
  save_checkpoint(file, info, state.actor, *state.optimizer);
}

std::unique_ptr<SlState> load_sl_checkpoint(const std::string& file) {
  const CheckpointInfo info = read_checkpoint_info(file);
  const SlConfig config = sl_config_from_text(info.config_text, file + " (config)");
  auto state = std::make_unique<SlState>(config, info.scaling);
  load_checkpoint(file, state->actor, state->optimizer.get());
  state->epochs_done = info.epoch;
  return state;
}

}  // namespace vpf::trainer
