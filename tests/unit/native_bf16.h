#pragma once
// bf16 training tests run where the CPU computes bfloat16 natively (avx512_bf16, amx_bf16).
// Elsewhere libtorch emulates it, ~24x slower than fp32 and with other kernels, so they skip
// and say why; VPF_CPU_FEATURES=-avx512_bf16 takes this path on a machine with the flag.

#include <gtest/gtest.h>

#include "pipeline/cpu_features.h"

#define VPF_SKIP_UNLESS_NATIVE_BF16()                                                      \
  if (!::vpf::cpu_has_native_bf16())                                                       \
  GTEST_SKIP() << "bf16 is emulated on this CPU (" << ::vpf::native_bf16_reason() << "): " \
               << "bf16 training runs natively only with avx512_bf16 or amx_bf16"
