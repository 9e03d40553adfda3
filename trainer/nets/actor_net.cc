#include "trainer/nets/actor_net.h"

#include "trainer/nets/joined_forward.h"

#include <torch/nn/modules/activation.h>
#include <torch/nn/modules/conv.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/pooling.h>

namespace vpf::trainer {
namespace {

namespace nn = torch::nn;

// In place: the activations are not kept twice (the layer before never needs its output for
// its gradient, and ReLU's own backward uses the result). Same numbers, less memory traffic.
nn::ReLU relu() { return nn::ReLU(nn::ReLUOptions(/*inplace=*/true)); }

nn::Conv2d conv5x5(int64_t in, int64_t out) {  // stride 1, padding 0 ("valid")
  return nn::Conv2d(nn::Conv2dOptions(in, out, 5));
}

}  // namespace

// paper Table I, row by row. PyTorch's default initialisation [ours: the paper does not say].
ActorImpl::ActorImpl(int64_t cue_dims) : cue_dims_(cue_dims) {
  nn::Sequential s;
  s->push_back("conv1", conv5x5(kImageChannels, 32));  // 64 -> 60
  s->push_back("relu1", relu());
  s->push_back("conv2", conv5x5(32, 128));  // 60 -> 56
  s->push_back("relu2", relu());
  s->push_back("pool2", nn::MaxPool2d(nn::MaxPool2dOptions(2)));  // 56 -> 28
  s->push_back("conv3", conv5x5(128, 128));                       // 28 -> 24
  s->push_back("relu3", relu());
  s->push_back("pool3", nn::MaxPool2d(nn::MaxPool2dOptions(2)));  // 24 -> 12
  s->push_back("conv4", conv5x5(128, 32));                        // 12 -> 8
  s->push_back("relu4", relu());
  s->push_back("flatten", nn::Flatten());  // 8 * 8 * 32 = 2048
  s->push_back("dense1", nn::Linear(2048 + (cue_dims > 0 ? kCueFeatures : 0), 256));
  s->push_back("relu5", relu());
  s->push_back("dense2", nn::Linear(256, 1024));
  s->push_back("relu6", relu());
  s->push_back("dense3", nn::Linear(1024, 2));
  s->push_back("tanh", nn::Tanh());
  layers_ = register_module("layers", s);
  if (cue_dims > 0) {
    nn::Sequential cue;
    cue->push_back("dense", nn::Linear(cue_dims, kCueFeatures));
    cue->push_back("relu", relu());
    cue_layers_ = register_module("cue", cue);
  }
}

torch::Tensor ActorImpl::forward(const torch::Tensor& images, const torch::Tensor& cue) {
  if (cue_dims_ == 0) return layers_->forward(images);
  return forward_joined(layers_, images, cue_layers_->forward(cue));
}

}  // namespace vpf::trainer
