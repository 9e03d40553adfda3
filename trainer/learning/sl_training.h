#pragma once
// The supervised training loop of paper §4 as plain functions over in-memory tensors:
// per epoch a seeded shuffle, batches of 32, +-10 % random brightness, MAE (L1) loss
// on the Eq. 1-2 normalised targets, Adam at the schedule's learning rate, then the
// test-set loss without augmentation. The randomness of epoch e depends only on
// (seed, e), so a run resumed from a checkpoint at epoch e continues exactly as the
// uninterrupted run would have.

#include <cstdint>
#include <functional>

#include "trainer/learning/sl_dataset.h"
#include "trainer/learning/sl_epoch_stats.h"
#include "trainer/learning/sl_state.h"

namespace vpf::trainer {

// Targets normalised once for the whole run.
struct SlData {
  SlData(const SlDataset& train, const SlDataset& test, const OutputScaling& scaling);
  SlDataset train, test;
  torch::Tensor train_targets, test_targets;  // float32 [N, 2] in [-1, 1]
};

SlEpochStats run_sl_epoch(SlState& state, const SlData& data);

struct SlHooks {
  std::function<void(const SlEpochStats&, SlState&)> on_epoch;  // after each epoch (epochs_done updated)
  std::function<bool()> should_stop;                            // checked before each epoch
};

// Runs epochs state.epochs_done .. state.config.epochs - 1.
void train_supervised(SlState& state, const SlData& data, const SlHooks& hooks = {});

// Test-set MAE (normalised, metres) of the actor as it is, no augmentation.
std::pair<double, double> evaluate_sl(SlState& state, const SlDataset& set, const torch::Tensor& targets);

}  // namespace vpf::trainer
