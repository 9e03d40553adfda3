#pragma once
// A checkpoint that the cases of one test file share, trained once and cached in the build
// tree (build/test_cache/NAME; the name says what made it).
//
// ctest trains it in a step of its own before the file's cases: a file that defines
// TEST(SuiteCheckpoint, IsTrained) gets a "<file>.TrainsItsSuiteCheckpoint" test with a long
// timeout, and its other cases require it (tests/integration/CMakeLists.txt). A slow machine
// then makes that step slow instead of a case red. A case run by hand trains it on first use.
// Training happens in a fresh folder renamed into place when done, so a run that is killed
// leaves no half-made cache behind.

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>

#include "tests/integration/child_process.h"

namespace vpf::testing {

// Generous on purpose: the ctest step's own timeout is what bounds it.
constexpr std::chrono::seconds kSuiteTrainingLimit{3000};

// `train` fills the folder it is given; `relative_file` is the checkpoint inside it. Returns
// the cached checkpoint's path, or "" when training failed (the failure is reported by
// `train`'s own expectations).
inline std::string suite_checkpoint(const std::string& name, const std::string& relative_file,
                                    const std::function<void(const std::filesystem::path& dir)>& train) {
  namespace fs = std::filesystem;
  const fs::path cache = fs::path(VPF_BUILD_DIR) / "test_cache";
  const fs::path done = cache / name;
  if (fs::exists(done / relative_file)) return (done / relative_file).string();
  const fs::path partial = cache / (name + ".partial." + std::to_string(getpid()));
  fs::remove_all(partial);
  fs::create_directories(partial);
  train(partial);
  if (!fs::exists(partial / relative_file)) {
    fs::remove_all(partial);
    return "";
  }
  std::error_code error;
  fs::remove_all(done, error);  // a stale folder without the file
  fs::rename(partial, done, error);
  if (error) fs::remove_all(partial);  // another process finished first: use its copy
  return fs::exists(done / relative_file) ? (done / relative_file).string() : "";
}

// The usual `train`: `vpf train sl SL_ARGS` learning from `vpf sim --mode expert SIM_ARGS`
// over DDS (the trainer starts first, so it misses no frame); both must exit 0.
inline void train_sl_on_expert(const std::vector<std::string>& sl_args, const std::vector<std::string>& sim_args) {
  std::vector<std::string> train = {"sl"};
  train.insert(train.end(), sl_args.begin(), sl_args.end());
  std::vector<std::string> sim = {"--mode", "expert"};
  sim.insert(sim.end(), sim_args.begin(), sim_args.end());
  ChildProcess trainer("vpf-train", train);
  ChildProcess expert("vpf-sim", sim);
  EXPECT_EQ(expert.wait(kSuiteTrainingLimit), 0) << expert.stderr_text();
  EXPECT_EQ(trainer.wait(kSuiteTrainingLimit), 0) << trainer.stderr_text();
}

}  // namespace vpf::testing
