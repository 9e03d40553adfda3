#pragma once
// What this machine's CPU can do, for defaults that depend on it (no libtorch here: the
// demo, which trains nothing itself, chooses with it too).

namespace vpf {

// bfloat16 in hardware (the avx512_bf16 or amx_bf16 flag in /proc/cpuinfo): where libtorch's
// CPU autocast runs bf16 natively instead of emulating it.
bool cpu_has_native_bf16();

}  // namespace vpf
