#pragma once
// What this machine's CPU can do, for defaults that depend on it (no libtorch here: the
// demo, which trains nothing itself, chooses with it too).
//
// VPF_CPU_FEATURES hides flags of /proc/cpuinfo from these decisions, so a machine with a
// feature can take the code paths of one without it: "-avx512_bf16,-amx_bf16" (a comma-
// or space-separated list, each name prefixed by '-'; a name the CPU lacks is fine). A
// malformed entry throws UsageError naming the variable and the entry. libtorch picks its
// own kernels from CPUID: scripts/as_cpu.sh caps those too (docs/cpu.md).

#include <set>
#include <string>

namespace vpf {

// The flags VPF_CPU_FEATURES=`mask` hides; throws UsageError on an entry without a leading
// '-' or with characters no cpuinfo flag has.
std::set<std::string> parse_cpu_feature_mask(const std::string& mask);

// The first CPU's flags (`cpuinfo_text` in /proc/cpuinfo's format) without those `mask`
// hides.
std::set<std::string> visible_cpu_flags(const std::string& cpuinfo_text, const std::string& mask);

// bfloat16 in hardware (the avx512_bf16 or amx_bf16 flag in /proc/cpuinfo, after
// VPF_CPU_FEATURES): where libtorch's CPU autocast runs bf16 natively instead of emulating it.
bool cpu_has_native_bf16();
bool cpu_has_native_bf16(const std::set<std::string>& flags);

// Why bf16 is or is not native here, for logs and test skips: e.g. "this CPU has
// avx512_bf16" or "no avx512_bf16 or amx_bf16 flag in /proc/cpuinfo (hidden by
// VPF_CPU_FEATURES=-avx512_bf16)".
std::string native_bf16_reason();

// Measured with vpf_bench_trainer_sl_throughput (2 threads, the paper's actor): emulated bf16
// trains this many times slower than fp32 on a CPU without native bf16 (docs/cpu.md).
constexpr double kEmulatedBf16Slowdown = 24;

// The warning a bf16 run on such a CPU gives: what is missing, what it costs, what to use.
std::string emulated_bf16_warning();

// CPU time the hypervisor took from this machine's CPUs since boot, all CPUs together
// ("steal", /proc/stat), in ms; 0 where the kernel does not count it. A difference over a
// measurement says how much of it the machine was not ours: timings and real-time bounds
// taken then do not describe the code.
double stolen_cpu_ms();

}  // namespace vpf
