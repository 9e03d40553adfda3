#include "trainer/nets/critic_net.h"

#include <torch/nn/modules/activation.h>
#include <torch/nn/modules/conv.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/pooling.h>

#include "trainer/nets/actor_net.h"
#include "trainer/nets/joined_forward.h"

namespace vpf::trainer {
namespace {

namespace nn = torch::nn;

// In place: the activations are not kept twice (the layer before never needs its output for
// its gradient, and ReLU's own backward uses the result). Same numbers, less memory traffic.
nn::ReLU relu() { return nn::ReLU(nn::ReLUOptions(/*inplace=*/true)); }

nn::Conv2d conv3x3(int64_t in, int64_t out) { return nn::Conv2d(nn::Conv2dOptions(in, out, 3)); }
nn::MaxPool2d pool2x2() { return nn::MaxPool2d(nn::MaxPool2dOptions(2)); }

}  // namespace

// paper Table III, row by row.
CriticImpl::CriticImpl(int64_t state_dims) : state_dims_(state_dims) {
  nn::Sequential s;
  s->push_back("conv1", conv3x3(kImageChannels, 32));  // 64 -> 62
  s->push_back("relu1", relu());
  s->push_back("pool1", pool2x2());        // 62 -> 31
  s->push_back("conv2", conv3x3(32, 32));  // 31 -> 29
  s->push_back("relu2", relu());
  s->push_back("pool2", pool2x2());        // 29 -> 14
  s->push_back("conv3", conv3x3(32, 32));  // 14 -> 12
  s->push_back("relu3", relu());
  s->push_back("pool3", pool2x2());        // 12 -> 6
  s->push_back("flatten", nn::Flatten());  // 6 * 6 * 32 = 1152
  s->push_back("dense1", nn::Linear(1152 + state_dims, 128));
  s->push_back("relu4", relu());
  s->push_back("dense2", nn::Linear(128, 1));
  layers_ = register_module("layers", s);
}

torch::Tensor CriticImpl::forward(const torch::Tensor& images, const torch::Tensor& state) {
  if (state_dims_ == 0) return layers_->forward(images);
  return forward_joined(layers_, images, state);
}

}  // namespace vpf::trainer
