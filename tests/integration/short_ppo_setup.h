#pragma once
// What a short PPO run in an integration test starts from: a gentle 25-waypoint S-curve
// (episodes of a few steps) and a tiny SL checkpoint trained on it on this machine.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/integration/child_process.h"
#include "tests/integration/suite_checkpoint.h"

namespace vpf::testing {

// 25 waypoints 1.5 cm apart: DIR/short.csv.
inline std::string write_short_path(const std::filesystem::path& dir) {
  const std::string file = (dir / "short.csv").string();
  std::ofstream out(file);
  out << "x_m,y_m\n";
  for (int i = 0; i < 25; ++i) {
    const double x = -0.18 + 0.015 * i;
    out << x << "," << 0.03 * std::sin(8.0 * x) << "\n";
  }
  return file;
}

// The tiny SL checkpoint a short PPO run starts from: one expert episode of that S-curve,
// one SL epoch, trained over DDS domain `domain` (shared memory) once for the suite and
// cached (tests/integration/suite_checkpoint.h: a file that uses it defines
// TEST(SuiteCheckpoint, IsTrained), so ctest trains it before the file's cases). The
// checkpoint's file, or "" (the failure is reported).
inline std::string short_sl_start(const std::string& domain) {
  return suite_checkpoint(
      "short_s_curve_ep1_epoch1", "sl/actor_sl_epoch0001.ckpt", [&](const std::filesystem::path& dir) {
        train_sl_on_expert({"--domain", domain, "--episodes", "1", "--epochs", "1", "--checkpoint-at", "0", "--threads",
                            "2", "--out", (dir / "sl").string(), "--quiet"},
                           {"--path", write_short_path(dir), "--domain", domain, "--quiet"});
      });
}

}  // namespace vpf::testing
