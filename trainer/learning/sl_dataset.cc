#include "trainer/learning/sl_dataset.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>
#include <vector>

#include "pipeline/errors.h"
#include "trainer/data/direction_cue.h"

namespace vpf::trainer {

SlDataset to_dataset(const ExpertSamples& samples) {
  const int64_t n = static_cast<int64_t>(samples.size());
  SlDataset set;
  set.images = torch::empty({n, 64, 64, 3}, torch::kUInt8);
  if (n) std::memcpy(set.images.data_ptr<uint8_t>(), samples.pixels.data(), n * kImageBytes);
  set.labels_m = torch::empty({n, 2}, torch::kFloat64);
  double* labels = set.labels_m.data_ptr<double>();
  for (int64_t i = 0; i < n; ++i) {
    labels[2 * i] = samples.action_m[i][0];
    labels[2 * i + 1] = samples.action_m[i][1];
  }
  set.cues = torch::empty({n, kCueDims}, torch::kFloat32);
  const std::vector<DirectionCue> cues = previous_step_cues(samples);
  if (n) std::memcpy(set.cues.data_ptr<float>(), cues.data(), n * sizeof(DirectionCue));
  return set;
}

std::pair<SlDataset, SlDataset> split_dataset(const SlDataset& all, double test_fraction, uint64_t seed) {
  const int64_t n = all.size();
  if (n < 2) throw InputError("supervised data set: need at least 2 samples to split, got " + std::to_string(n));
  if (!(test_fraction > 0 && test_fraction < 1))
    throw InputError("supervised data set: test fraction must be in (0, 1)");
  const int64_t n_test = std::clamp<int64_t>(std::llround(n * test_fraction), 1, n - 1);
  std::vector<int64_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  const auto pick = [&](int64_t from, int64_t count) {
    // Keep each part in data order: the split is a set, shuffling is per epoch.
    std::vector<int64_t> idx(order.begin() + from, order.begin() + from + count);
    std::sort(idx.begin(), idx.end());
    const torch::Tensor t = torch::tensor(idx, torch::kLong);
    return SlDataset{all.images.index_select(0, t), all.labels_m.index_select(0, t),
                     all.cues.defined() ? all.cues.index_select(0, t) : torch::Tensor()};
  };
  return {pick(n_test, n - n_test), pick(0, n_test)};
}

OutputScaling fit_output_scaling(const SlDataset& train) {
  const torch::Tensor labels = train.labels_m.to(torch::kFloat64).contiguous();
  const double* p = labels.data_ptr<double>();
  std::vector<OutputScaling::Vec> values(train.size());
  for (int64_t i = 0; i < train.size(); ++i) values[i] = {p[2 * i], p[2 * i + 1]};
  return OutputScaling::fit(values);
}

torch::Tensor normalise_labels(const torch::Tensor& labels_m, const OutputScaling& scaling) {
  const torch::Tensor labels = labels_m.to(torch::kFloat64).contiguous();
  torch::Tensor out = torch::empty({labels.size(0), 2}, torch::kFloat32);
  const double* in = labels.data_ptr<double>();
  float* o = out.data_ptr<float>();
  for (int64_t i = 0; i < labels.size(0); ++i) {
    const OutputScaling::Vec n = scaling.forward({in[2 * i], in[2 * i + 1]});
    o[2 * i] = static_cast<float>(n[0]);
    o[2 * i + 1] = static_cast<float>(n[1]);
  }
  return out;
}

}  // namespace vpf::trainer
