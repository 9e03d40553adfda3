#pragma once
// The actor CNN of paper Table I. Input: a batch of camera images, float NCHW
// [N, 3, 64, 64] in [0, 1] (see nets/image_input.h). Output: [N, 2] in (-1, 1), the
// normalised (dx, dy) of Eq. 1-2 (learning/output_scaling.h maps it to metres).
// Padding is "valid" (paper §4: the only choice that gives the 8*8*32 = 2048 flatten).
// Layer names are stable: checkpoints store parameters by them.
// Direction cue option [ours]: with cue_dims > 0 a cue vector [N, cue_dims] (the unit
// direction of the previous step, data/direction_cue.h) goes through its own dense layer
// ("cue", kCueFeatures, ReLU) and joins the flattened image features before dense1, which
// grows to match: with a fixed camera heading one image of a line does not say which way to
// travel. The cue's own layer is there because two inputs beside 2048 learn ~1000x slower
// under Adam (measured: SL on a set only the cue can fit hardly moved in 48 steps). cue_dims
// 0 is Table I exactly.

#include <torch/nn/module.h>
#include <torch/nn/modules/container/sequential.h>

namespace vpf::trainer {

constexpr int64_t kImageSidePx = 64;
constexpr int64_t kImageChannels = 3;
constexpr int64_t kCueFeatures = 64;

class ActorImpl : public torch::nn::Module {
 public:
  explicit ActorImpl(int64_t cue_dims = 0);
  // `cue` is ignored (may be undefined) when cue_dims is 0.
  torch::Tensor forward(const torch::Tensor& images, const torch::Tensor& cue = {});
  int64_t cue_dims() const { return cue_dims_; }
  torch::nn::Sequential& layers() { return layers_; }

 private:
  torch::nn::Sequential layers_;
  torch::nn::Sequential cue_layers_{nullptr};  // only with a cue
  int64_t cue_dims_ = 0;
};
TORCH_MODULE(Actor);

}  // namespace vpf::trainer
