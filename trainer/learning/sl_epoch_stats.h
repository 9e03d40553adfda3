#pragma once
// What one supervised epoch measured. Torch-free: the CSV log and progress lines use it.

#include <cstdint>

namespace vpf::trainer {

struct SlEpochStats {
  int64_t epoch = 0;  // 0-based index of the epoch just run
  double learning_rate = 0;
  double train_loss = 0;   // MAE of normalised outputs, mean over the epoch's batches (augmented)
  double test_loss = 0;    // MAE of normalised outputs on the test split
  double train_mae_m = 0;  // the same errors in metres, averaged over dx and dy
  double test_mae_m = 0;
  double seconds = 0;  // wall time of the epoch
  int64_t train_samples = 0;
};

}  // namespace vpf::trainer
