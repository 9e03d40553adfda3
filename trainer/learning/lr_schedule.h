#pragma once
// The paper's supervised learning-rate schedule (paper §4), by 0-based epoch e:
//   e < 100: 1e-4;  100 <= e < 200: 1e-5;  200 <= e < 400: 1e-6;  e >= 400: 5e-7.

#include <cstdint>

namespace vpf::trainer {

double sl_learning_rate(int64_t epoch);

}  // namespace vpf::trainer
