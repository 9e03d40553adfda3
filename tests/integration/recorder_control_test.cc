// Replay and record take pause / resume / stop over vpf/recorder_control and report on
// vpf/recorder_status; recordings split by size into several valid files.
// DDS domains: 127 (control), 128 (split).
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <optional>
#include <thread>

#include "pipeline/writer.h"
#include "recorder/record_session.h"
#include "tests/integration/child_process.h"
#include "tests/integration/dds_test_support.h"
#include "tests/integration/recording_test_support.h"

namespace vpf::testing {
namespace {

std::string record_sim_episodes(const std::string& file, const std::string& domain,
                                const std::vector<std::string>& extra, const std::vector<std::string>& sim_args) {
  std::vector<std::string> args = {"-o", file, "--domain", domain, "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  ChildProcess recorder("vpf-record", args);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  std::vector<std::string> sim = {"--domain", domain, "--quiet"};
  sim.insert(sim.end(), sim_args.begin(), sim_args.end());
  EXPECT_EQ(run_to_end("vpf-sim", sim), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  recorder.signal(SIGINT);
  EXPECT_EQ(recorder.wait(std::chrono::seconds(30)), 0) << recorder.stderr_text();
  return recorder.stdout_text();
}

std::optional<msg::RecorderStatus> wait_for_state(Reader<msg::RecorderStatus>& status, const std::string& state,
                                                  std::chrono::seconds timeout) {
  std::optional<msg::RecorderStatus> found;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!found && std::chrono::steady_clock::now() < deadline)
    status.take_each(
        [&](const Sample<msg::RecorderStatus>& s) {
          if (s.data.source() == "replay" && s.data.state() == state) found = s.data;
        },
        std::chrono::milliseconds(50));
  return found;
}

TEST(RecorderControl, ReplayPausesResumesAndStopsOnCommand) {
  const std::string file = temp_file("control.mcap");
  // ~3.6 s of recorded time (paced at 100 Hz), replayed at a tenth of real time below.
  record_sim_episodes(file, "127", {}, {"--path", "train", "--rate-hz", "100", "--max-steps", "400"});

  Participant participant(test_dds(127));
  Writer<msg::RecorderControl> control(participant);
  Reader<msg::RecorderStatus> status(participant);
  // Dropped once the pause is checked: a reader that stops taking holds up a lossless
  // stream, and the replay's end (waiting for every reader's acknowledgement) with it.
  std::optional<Reader<msg::Observation>> observations;
  observations.emplace(participant);
  // A tenth of real time: ~36 s of replay, so that on a slow machine (late discovery, two
  // tests at once) the pause and the resume still fall well inside it rather than near its
  // end (CI here saw "running" not come back after the resume at a quarter). The STOP below
  // ends it early, so the test does not take longer.
  ChildProcess replay("vpf-replay", {file, "--domain", "127", "--quiet", "--rate", "0.1"});
  ASSERT_TRUE(wait_for_state(status, "running", std::chrono::seconds(20))) << replay.stderr_text();

  auto command = [&](msg::ControlKind kind) {
    msg::RecorderControl c;
    c.target("replay");
    c.kind(kind);
    ASSERT_TRUE(control.write(c));
  };
  command(msg::CONTROL_PAUSE);
  const auto paused = wait_for_state(status, "paused", std::chrono::seconds(5));
  ASSERT_TRUE(paused);
  // While paused, nothing more arrives.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  while (observations->take_each([](const auto&) {}, std::chrono::milliseconds(50))) {
  }
  size_t during_pause = 0;
  observations->take_each([&](const auto&) { ++during_pause; }, std::chrono::milliseconds(700));
  EXPECT_EQ(during_pause, 0u);
  observations.reset();

  command(msg::CONTROL_RESUME);
  ASSERT_TRUE(wait_for_state(status, "running", std::chrono::seconds(10)));
  command(msg::CONTROL_STOP);
  const auto finished = wait_for_state(status, "finished", std::chrono::seconds(10));
  ASSERT_TRUE(finished) << replay.stderr_text();
  EXPECT_LT(finished->messages(), read_recording(file).size());  // stopped before the end
  EXPECT_EQ(replay.wait(std::chrono::seconds(20)), 0) << replay.stderr_text();
  std::filesystem::remove(file);
}

TEST(RecorderControl, SplitBySizeGivesSeveralValidFilesHoldingEverything) {
  const std::string file = temp_file("split.mcap");
  record_sim_episodes(file, "128", {"--split-size", "400000", "--flush-interval", "0.1"},
                      {"--path", "test", "--episodes", "2", "--rate-hz", "400"});
  size_t files = 0, observations = 0;
  for (size_t i = 0; std::filesystem::exists(recorder::split_file_name(file, i)); ++i) {
    ++files;
    observations += payloads(read_recording(recorder::split_file_name(file, i)), "vpf/observation").size();
    std::filesystem::remove(recorder::split_file_name(file, i));
  }
  EXPECT_GE(files, 3u);
  EXPECT_EQ(observations, 290u);
}

}  // namespace
}  // namespace vpf::testing
