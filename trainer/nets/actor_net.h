#pragma once
// The actor CNN of paper Table I. Input: a batch of camera images, float NCHW
// [N, 3, 64, 64] in [0, 1] (see nets/image_input.h). Output: [N, 2] in (-1, 1), the
// normalised (dx, dy) of Eq. 1-2 (learning/output_scaling.h maps it to metres).
// Padding is "valid" (paper §4: the only choice that gives the 8*8*32 = 2048 flatten).
// Layer names are stable: checkpoints store parameters by them.

#include <torch/nn/module.h>
#include <torch/nn/modules/container/sequential.h>

namespace vpf::trainer {

constexpr int64_t kImageSidePx = 64;
constexpr int64_t kImageChannels = 3;

class ActorImpl : public torch::nn::Module {
 public:
  ActorImpl();
  torch::Tensor forward(const torch::Tensor& images);
  torch::nn::Sequential& layers() { return layers_; }

 private:
  torch::nn::Sequential layers_;
};
TORCH_MODULE(Actor);

}  // namespace vpf::trainer
