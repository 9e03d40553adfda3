#pragma once
// The in-memory supervised data set D(x_i, y_i) of paper §4: camera images and the
// expert's step to the next waypoint, in metres. The training loop works on these
// tensors only, whoever filled them (DDS collection, a test, a benchmark).

#include <cstdint>
#include <utility>

#include <torch/types.h>

#include "trainer/data/expert_samples.h"
#include "trainer/learning/output_scaling.h"

namespace vpf::trainer {

struct SlDataset {
  torch::Tensor images;    // uint8 [N, 64, 64, 3], RGB HWC as in vpf/observation
  torch::Tensor labels_m;  // float64 [N, 2]: (dx_m, dy_m)
  torch::Tensor cues;      // float32 [N, 2]: the previous step's direction (data/direction_cue.h);
                           // may be undefined for an actor without a cue
  int64_t size() const { return images.defined() ? images.size(0) : 0; }
};

// Copies DDS-collected pairs into tensors, with each sample's direction cue.
SlDataset to_dataset(const ExpertSamples& samples);

// Seeded 90/10 style split (paper §4): test gets round(N * test_fraction) samples, at
// least 1; the rest train. Throws InputError for fewer than 2 samples.
std::pair<SlDataset, SlDataset> split_dataset(const SlDataset& all, double test_fraction, uint64_t seed);

// Eq. 1-2 fitted on these labels.
OutputScaling fit_output_scaling(const SlDataset& train);

// labels_m [N, 2] -> float32 [N, 2] in [-1, 1] (the actor's targets).
torch::Tensor normalise_labels(const torch::Tensor& labels_m, const OutputScaling& scaling);

}  // namespace vpf::trainer
