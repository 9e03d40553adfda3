#pragma once
// The one way an input beside the image joins a network [ours]: the actor's direction cue and
// the asymmetric critic's path state. The layers run in order; after "flatten" (the first 2-D
// output) `extra` [N, k] is appended to the image features, in their dtype (bf16 under
// autocast), so the dense layer after it sees both.

#include <torch/nn/modules/container/sequential.h>

namespace vpf::trainer {

inline torch::Tensor forward_joined(torch::nn::Sequential& layers, const torch::Tensor& images,
                                    const torch::Tensor& extra) {
  torch::Tensor x = images;
  bool joined = false;
  for (auto& layer : *layers) {
    x = layer.forward(x);
    if (!joined && x.dim() == 2) {
      x = torch::cat({x, extra.to(x.scalar_type())}, 1);
      joined = true;
    }
  }
  return x;
}

}  // namespace vpf::trainer
