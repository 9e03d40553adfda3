// A recorder killed with SIGKILL while recording at full rate loses at most its last
// flush interval: `vpf bag recover` turns the cut file into a valid indexed one holding
// every message up to the last flush, with no hole before it.
// DDS domains: 122.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <thread>

#include "pipeline/clock.h"
#include "tests/integration/child_process.h"
#include "tests/integration/recording_test_support.h"

namespace vpf::testing {
namespace {

TEST(RecorderFault, KilledRecorderIsRecoveredUpToTheLastFlush) {
  const std::string cut = temp_file("killed.mcap"), fixed = temp_file("recovered.mcap");
  ChildProcess recorder("vpf-record", {"-o", cut, "--domain", "122", "--flush-interval", "0.5", "--quiet"});
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  // Unpaced: as fast as the recorder takes it, for longer than we let the recorder live.
  ChildProcess sim("vpf-sim", {"--path", "train", "--episodes", "200", "--domain", "122", "--quiet"});
  std::this_thread::sleep_for(std::chrono::seconds(4));
  const uint64_t killed_at_ns = static_cast<uint64_t>(wall_clock_ns());
  recorder.signal(SIGKILL);
  recorder.wait(std::chrono::seconds(10));
  sim.signal(SIGINT);
  sim.wait(std::chrono::seconds(30));

  std::string err, out;
  EXPECT_NE(run_to_end("vpf-bag", {"info", cut}, &err, &out), -1);  // readable (scanned), or a clear error
  ASSERT_EQ(run_to_end("vpf-bag", {"recover", cut, fixed}, &err, &out), 0) << err;
  expect_recovered_up_to_the_kill(fixed, killed_at_ns);  // a valid, indexed file, no hole
  std::filesystem::remove(cut);
  std::filesystem::remove(fixed);
}

}  // namespace
}  // namespace vpf::testing
