#include "trainer/nets/network_summary.h"

#include <cstdio>
#include <sstream>

#include "trainer/nets/actor_net.h"
#include "trainer/nets/critic_net.h"

namespace vpf::trainer {
namespace {

std::string kind_of(const torch::nn::Module& layer) {
  std::ostringstream out;
  layer.pretty_print(out);  // e.g. "torch::nn::Conv2d(3, 32, kernel_size=[5, 5], stride=[1, 1])"
  std::string text = out.str();
  if (text.rfind("torch::nn::", 0) == 0) text = text.substr(11);
  const std::string pool_defaults = ", padding=[0, 0], dilation=[1, 1], ceil_mode=false";
  if (const size_t at = text.find(pool_defaults); at != std::string::npos) text.erase(at, pool_defaults.size());
  return text;
}

NetworkSummary summarise(const std::string& name, torch::nn::Sequential& layers) {
  torch::NoGradGuard no_grad;
  NetworkSummary summary{name, {}, 0};
  const auto children = layers->named_children();  // in push_back order, as the Sequential runs them
  torch::Tensor x = torch::zeros({1, kImageChannels, kImageSidePx, kImageSidePx});
  size_t i = 0;
  for (auto& any : *layers) {
    x = any.forward(x);
    const auto& child = children[i++];
    LayerSummary layer{child.key(), kind_of(*child.value()), {}, 0};
    for (int64_t d = 1; d < x.dim(); ++d) layer.output_shape.push_back(x.size(d));
    for (const auto& p : child.value()->parameters()) layer.parameters += p.numel();
    summary.total_parameters += layer.parameters;
    summary.layers.push_back(layer);
  }
  return summary;
}

std::string shape_text(const std::vector<int64_t>& shape) {
  std::string text;
  for (int64_t d : shape) text += (text.empty() ? "" : " x ") + std::to_string(d);
  return text;
}

}  // namespace

NetworkSummary summarise_actor() {
  Actor actor;
  return summarise("actor (paper Table I)", actor->layers());
}

NetworkSummary summarise_critic() {
  Critic critic;
  return summarise("critic (paper Table III)", critic->layers());
}

std::string format_summary(const NetworkSummary& s) {
  std::string out = s.name + ": input 3 x 64 x 64 (C x H x W, float in [0, 1])\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-8s %-54s %-16s %12s\n", "layer", "kind", "output (CxHxW)", "parameters");
  out += line;
  for (const LayerSummary& l : s.layers) {
    std::snprintf(line, sizeof line, "  %-8s %-54s %-16s %12lld\n", l.name.c_str(), l.kind.c_str(),
                  shape_text(l.output_shape).c_str(), static_cast<long long>(l.parameters));
    out += line;
  }
  std::snprintf(line, sizeof line, "  total parameters: %lld (%.2f MB as float32)\n",
                static_cast<long long>(s.total_parameters), s.total_parameters * 4.0 / 1e6);
  return out + line;
}

}  // namespace vpf::trainer
