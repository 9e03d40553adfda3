#pragma once
// Numeric precision of the training passes [ours]: fp32, or bf16 through libtorch's CPU
// autocast (convolutions and matrix products in bfloat16, accumulation, weights, optimiser
// state and losses in fp32). Inference (rollouts, evaluation, the gateway) always runs in
// fp32, so a checkpoint behaves the same whatever precision trained it.
// Measured speed-up: bench/trainer_sl_throughput.cc.

#include <string>

namespace vpf::trainer {

enum class Precision { fp32, bf16 };

// "fp32" | "bf16" | "auto"; throws UsageError naming `option` otherwise. auto (the
// commands' default) is bf16 where the CPU computes bfloat16 natively (AVX-512 BF16 or AMX):
// there it trained the actor 1.9-2.5x faster than PyTorch fp32 and to the same closed-loop
// error as fp32 across 5 seeds (docs/benchmarks.md). Elsewhere autocast would emulate
// bfloat16, slower than fp32, so auto is fp32, and an explicit bf16 there logs one warning
// per process with the measured slowdown (pipeline/cpu_features.h).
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
