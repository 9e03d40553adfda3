// The training precision follows the CPU, and VPF_CPU_FEATURES takes a machine with native
// bfloat16 down the code paths of one without it (as scripts/as_cpu.sh and .ci/run do):
// --precision auto trains in fp32 there, an explicit bf16 trains but warns with the measured
// slowdown, and a malformed mask is one clear usage error.
// DDS domains: 201, 202.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "tests/integration/child_process.h"
#include "tests/integration/short_ppo_setup.h"

namespace vpf::testing {
namespace {

namespace fs = std::filesystem;

constexpr const char* kNoBf16 = "-avx512_bf16,-amx_bf16";

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("vpf_precision_it_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// One expert episode, one epoch, under `precision`: the trainer's stderr (exit code checked).
std::string train_one_epoch(const std::string& name, const std::string& precision, const std::string& domain) {
  const fs::path dir = temp_dir(name);
  ChildProcess trainer("vpf-train", {"sl", "--domain", domain, "--episodes", "1", "--epochs", "1", "--threads", "2",
                                     "--precision", precision, "--out", (dir / "sl").string()});
  ChildProcess sim("vpf-sim", {"--mode", "expert", "--path", write_short_path(dir), "--domain", domain, "--quiet"});
  EXPECT_EQ(sim.wait(std::chrono::seconds(60)), 0) << sim.stderr_text();
  EXPECT_EQ(trainer.wait(std::chrono::seconds(240)), 0) << trainer.stderr_text();
  EXPECT_TRUE(fs::exists(dir / "sl" / "actor_sl_epoch0001.ckpt")) << trainer.stderr_text();
  fs::remove_all(dir);
  return trainer.stderr_text();
}

TEST(PrecisionOnACpuWithoutBf16, AutoTrainsInFp32WithoutAWarning) {
  setenv("VPF_CPU_FEATURES", kNoBf16, 1);  // this case's process and its children only
  const std::string err = train_one_epoch("auto", "auto", "201");
  EXPECT_NE(err.find("precision = fp32"), std::string::npos) << err;
  EXPECT_EQ(err.find("emulates bfloat16"), std::string::npos) << err;
}

TEST(PrecisionOnACpuWithoutBf16, ExplicitBf16TrainsButWarnsWithTheSlowdown) {
  setenv("VPF_CPU_FEATURES", kNoBf16, 1);
  // Under scripts/as_cpu.sh avx2, oneDNN capped at AVX2 has no bf16 kernel, and libtorch,
  // which reads CPUID, would still ask it for one: this case checks vpf's warning, so its
  // trainer runs on the real kernels.
  unsetenv("ONEDNN_MAX_CPU_ISA");
  unsetenv("ATEN_CPU_CAPABILITY");
  const std::string err = train_one_epoch("bf16", "bf16", "202");
  EXPECT_NE(err.find("precision = bf16"), std::string::npos) << err;
  EXPECT_NE(err.find("[warning] bf16 training requested, but no avx512_bf16 or amx_bf16 flag"), std::string::npos)
      << err;
  EXPECT_NE(err.find("24x slower than fp32"), std::string::npos) << err;
  EXPECT_NE(err.find("VPF_CPU_FEATURES=" + std::string(kNoBf16)), std::string::npos) << err;  // says why
}

TEST(PrecisionOnACpuWithoutBf16, AMalformedMaskIsOneUsageError) {
  setenv("VPF_CPU_FEATURES", "avx512_bf16", 1);  // no leading '-'
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"sl", "--precision", "auto", "--domain", "201"},
        std::vector<std::string>{"ppo", "--init", "x.ckpt", "--domain", "201"}}) {
    std::string err;
    EXPECT_EQ(run_to_end("vpf-train", args, &err), 2) << err;
    EXPECT_NE(err.find("VPF_CPU_FEATURES: 'avx512_bf16' is not '-FLAG'"), std::string::npos) << err;
  }
}

}  // namespace
}  // namespace vpf::testing
