#pragma once
// `vpf train --describe`: every layer of the actor (Table I) and the critic (Table III)
// with its output shape and parameter count, found by pushing one image through each
// layer in turn (so the shapes printed are the shapes computed, not a restatement).
// Torch-free header: train_main.cc includes it.

#include <cstdint>
#include <string>
#include <vector>

namespace vpf::trainer {

struct LayerSummary {
  std::string name;                   // e.g. "conv1"
  std::string kind;                   // e.g. "Conv2d(3, 32, 5x5)"
  std::vector<int64_t> output_shape;  // for one image, batch dimension left out
  int64_t parameters = 0;
};

struct NetworkSummary {
  std::string name;  // "actor (paper Table I)"
  std::vector<LayerSummary> layers;
  int64_t total_parameters = 0;
};

NetworkSummary summarise_actor();
NetworkSummary summarise_critic();
std::string format_summary(const NetworkSummary& summary);

}  // namespace vpf::trainer
