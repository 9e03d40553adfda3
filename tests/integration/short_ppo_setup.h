#pragma once
// What a short PPO run in an integration test starts from: a gentle 25-waypoint S-curve
// (episodes of a few steps) and a tiny SL checkpoint trained on it on this machine.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/integration/child_process.h"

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

// One expert episode, one SL epoch, on DDS domain `domain` (shared memory): the
// checkpoint's file, or "" (the failure is reported).
inline std::string make_sl_start(const std::filesystem::path& dir, const std::string& path, const std::string& domain) {
  ChildProcess sl("vpf-train", {"sl", "--domain", domain, "--episodes", "1", "--epochs", "1", "--threads", "2", "--out",
                                (dir / "sl").string(), "--quiet"});
  EXPECT_EQ(run_to_end("vpf-sim", {"--mode", "expert", "--path", path, "--domain", domain, "--quiet"}), 0);
  const int code = sl.wait(std::chrono::seconds(90));
  EXPECT_EQ(code, 0) << sl.stderr_text();
  const std::string checkpoint = (dir / "sl" / "actor_sl_epoch0001.ckpt").string();
  return code == 0 && std::filesystem::exists(checkpoint) ? checkpoint : "";
}

}  // namespace vpf::testing
