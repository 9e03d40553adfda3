// The one libtorch translation unit of vpf eval.
#include "trainer/policy/checkpoint_policy.h"

#include <ATen/Parallel.h>
#include <torch/torch.h>

#include <memory>

#include "pipeline/errors.h"
#include "trainer/data/direction_cue.h"
#include "trainer/learning/checkpoint.h"
#include "trainer/learning/sl_config.h"
#include "trainer/nets/image_input.h"
#include "trainer/policy/checkpoint_frame.h"

namespace vpf::policy {
namespace {

// Shared by the returned function: the module lives as long as the policy does.
struct Model {
  trainer::Actor actor{nullptr};
  trainer::OutputScaling scaling;
};

}  // namespace

CheckpointPolicy load_checkpoint_policy(const std::string& file, int threads) {
  at::set_num_threads(threads < 1 ? 1 : threads);  // libtorch defaults to 1 here (measured here)
  auto model = std::make_shared<Model>();
  const trainer::SlConfig config =
      trainer::sl_config_from_text(trainer::read_checkpoint_info(file).config_text, file + " (config)");
  model->actor = trainer::Actor(trainer::actor_cue_dims(config));
  // Weights only: no optimiser is given, so its state in the file is not needed.
  const trainer::CheckpointInfo info = trainer::load_checkpoint(file, model->actor, nullptr);
  if (!info.scaling.fitted()) throw InputError("checkpoint '" + file + "': holds no fitted output scaling (Eq. 1-2)");
  model->scaling = info.scaling;
  model->actor->eval();
  // Channels-last: the camera bytes are NHWC already; measured faster for the convolutions
  // (bench/trainer_sl_throughput.cc). Inference only, so it cannot change what was learnt.
  trainer::set_channels_last(*model->actor, true);

  CheckpointPolicy policy;
  policy.file = file;
  policy.action_frame = action_frame_of(info.config_text, file);
  policy.realism = realism_of(info.config_text);
  policy.epoch = info.epoch;
  policy.has_critic = info.has_critic;
  policy.scaling_text = info.scaling.describe();
  policy.direction_cue = config.direction_cue;
  policy.conventions = config.conventions;
  policy.act = [model](const uint8_t* rgb, const Eigen::Vector2d& previous_step_m) {
    torch::NoGradGuard no_grad;
    const torch::Tensor input = trainer::images_to_input(trainer::pixels_to_tensor(rgb, 1), true);
    torch::Tensor cue;
    if (model->actor->cue_dims() > 0) {
      const trainer::DirectionCue c = trainer::direction_cue(previous_step_m.x(), previous_step_m.y());
      cue = torch::tensor({c[0], c[1]}, torch::kFloat32).reshape({1, trainer::kCueDims});
    }
    const torch::Tensor out = model->actor->forward(input, cue).to(torch::kDouble).contiguous();
    const auto a = out.accessor<double, 2>();
    const trainer::OutputScaling::Vec step_m = model->scaling.inverse({a[0][0], a[0][1]});
    return Eigen::Vector2d(step_m[0], step_m[1]);
  };
  return policy;
}

}  // namespace vpf::policy
