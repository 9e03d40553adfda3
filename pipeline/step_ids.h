#pragma once
// How step numbers in a StepKey are spent: an episode's steps count 0, 1, 2, ...; the
// expert's corrective (off-path) samples take ids from kCorrectiveStepBase up,
// kCorrectiveStepBase + step * K + k, so episode bookkeeping by step number is unchanged.

#include <cstdint>

namespace vpf {

constexpr std::uint32_t kCorrectiveStepBase = 1u << 24;

}  // namespace vpf
