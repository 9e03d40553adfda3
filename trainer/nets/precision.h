#pragma once
// Numeric precision of the training passes [ours]: fp32, or bf16 through libtorch's CPU
// autocast (convolutions and matrix products in bfloat16, accumulation, weights, optimiser
// state and losses in fp32). Inference (rollouts, evaluation, the gateway) always runs in
// fp32, so a checkpoint behaves the same whatever precision trained it.
// Measured speed-up: bench/trainer_sl_throughput.cc.

#include <string>

namespace vpf::trainer {

enum class Precision { fp32, bf16 };

// "fp32" | "bf16"; throws UsageError naming `option` otherwise.
Precision parse_precision(const std::string& text, const std::string& option);
std::string precision_name(Precision p);

// While alive, forward passes run under CPU autocast when `p` is bf16 (nothing otherwise).
// Nestable; the previous autocast state comes back at the end of the scope.
class AutocastScope {
 public:
  explicit AutocastScope(Precision p);
  ~AutocastScope();
  AutocastScope(const AutocastScope&) = delete;
  AutocastScope& operator=(const AutocastScope&) = delete;

 private:
  bool active_ = false;
  bool was_enabled_ = false;
};

}  // namespace vpf::trainer
