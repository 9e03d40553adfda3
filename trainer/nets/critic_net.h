#pragma once
// The critic CNN of paper Table III. Input as the actor's (float NCHW [N, 3, 64, 64]
// in [0, 1]); output [N, 1], the state value (linear). Valid padding [ours, as the actor].
// Asymmetric option [ours]: with state_dims > 0 the flattened image features are joined by a
// state vector [N, state_dims] (the sim's path state) before dense1, which grows to match.
// The layer names stay Table III's, so image-only checkpoints load as before.

#include <torch/nn/module.h>
#include <torch/nn/modules/container/sequential.h>

namespace vpf::trainer {

class CriticImpl : public torch::nn::Module {
 public:
  explicit CriticImpl(int64_t state_dims = 0);
  // `state` is ignored (may be undefined) when state_dims is 0.
  torch::Tensor forward(const torch::Tensor& images, const torch::Tensor& state = {});
  int64_t state_dims() const { return state_dims_; }
  torch::nn::Sequential& layers() { return layers_; }

 private:
  torch::nn::Sequential layers_;
  int64_t state_dims_ = 0;
};
TORCH_MODULE(Critic);

}  // namespace vpf::trainer
