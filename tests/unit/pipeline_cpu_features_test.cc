// VPF_CPU_FEATURES: a machine with bf16 can take the code paths of one without it.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "pipeline/cpu_features.h"
#include "pipeline/errors.h"

namespace vpf {
namespace {

// Two CPUs as /proc/cpuinfo lists them: only the first one's flags count.
const char* kZen5Info =
    "processor\t: 0\nmodel name\t: AMD EPYC\nflags\t\t: fpu sse2 avx2 avx512f avx512_bf16 avx512_vnni\n\n"
    "processor\t: 1\nflags\t\t: fpu sse2\n";
const char* kZen3Info = "processor\t: 0\nflags\t\t: fpu sse2 avx2 fma\n";

TEST(CpuFeatures, NativeBf16IsTheFlagOfTheFirstCpu) {
  EXPECT_TRUE(cpu_has_native_bf16(visible_cpu_flags(kZen5Info, "")));
  EXPECT_FALSE(cpu_has_native_bf16(visible_cpu_flags(kZen3Info, "")));
  EXPECT_TRUE(cpu_has_native_bf16({"amx_bf16"}));
  EXPECT_EQ(visible_cpu_flags(kZen5Info, "").count("avx512_vnni"), 1u);
}

TEST(CpuFeatures, TheMaskHidesFlagsAsOnACpuWithoutThem) {
  const std::set<std::string> flags = visible_cpu_flags(kZen5Info, "-avx512_bf16");
  EXPECT_FALSE(cpu_has_native_bf16(flags));
  EXPECT_EQ(flags.count("avx512f"), 1u);  // only what was named is hidden
  const std::set<std::string> avx2 = visible_cpu_flags(kZen5Info, "-avx512_bf16, -amx_bf16,-avx512f -avx512_vnni");
  EXPECT_EQ(avx2, (std::set<std::string>{"fpu", "sse2", "avx2"}));
  // Hiding a flag the CPU lacks changes nothing.
  EXPECT_EQ(visible_cpu_flags(kZen3Info, "-avx512_bf16"), visible_cpu_flags(kZen3Info, ""));
}

TEST(CpuFeatures, AMalformedMaskIsOneErrorNamingTheVariableAndTheEntry) {
  for (const std::string bad : {"avx512_bf16", "-", "-AVX512", "+avx512_bf16", "-avx512_bf16,-bf16!"}) {
    try {
      parse_cpu_feature_mask(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("VPF_CPU_FEATURES"), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(parse_cpu_feature_mask("").empty());
  EXPECT_TRUE(parse_cpu_feature_mask(" , ").empty());
}

// The process's own answer and its reason agree (whatever this machine is).
TEST(CpuFeatures, TheReasonSaysWhatTheAnswerIs) {
  const std::string reason = native_bf16_reason();
  if (cpu_has_native_bf16())
    EXPECT_EQ(reason.rfind("this CPU has ", 0), 0u) << reason;
  else
    EXPECT_NE(reason.find("no avx512_bf16 or amx_bf16 flag"), std::string::npos) << reason;
}

// Steal is a counter since boot: never negative, never falling, and at most the CPU time of
// every CPU since boot (the gateway timing tests and the benchmarks subtract two readings).
TEST(CpuFeatures, StolenCpuTimeIsACounterThatNeverFalls) {
  const double first_ms = stolen_cpu_ms();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const double second_ms = stolen_cpu_ms();
  EXPECT_GE(first_ms, 0.0);
  EXPECT_GE(second_ms, first_ms);
  std::ifstream uptime("/proc/uptime");
  double up_s = 0;
  if (uptime >> up_s) EXPECT_LE(second_ms, up_s * 1000.0 * std::thread::hardware_concurrency() + 1000.0);
}

}  // namespace
}  // namespace vpf
