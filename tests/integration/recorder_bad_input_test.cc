// Bad input to the recorder commands: one clear error line, a non-zero exit, no crash,
// and what was already written stays readable.
// DDS domains: 123, 126.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>

#include <thread>

#include "tests/integration/child_process.h"
#include "tests/integration/recording_test_support.h"

namespace vpf::testing {
namespace {

void write_bytes(const std::string& file, const std::string& bytes) { std::ofstream(file, std::ios::binary) << bytes; }

size_t lines(const std::string& text) { return static_cast<size_t>(std::count(text.begin(), text.end(), '\n')); }

TEST(RecorderBadInput, UnreadableRecordingsGiveOneErrorLine) {
  const std::string empty = temp_file("empty.mcap"), text = temp_file("text.mcap");
  write_bytes(empty, "");
  write_bytes(text, "x_m,y_m\n0,0\n");
  for (const auto& file : {empty, text, std::string("/nonexistent/run.mcap")}) {
    for (const std::vector<std::string>& command : {std::vector<std::string>{"vpf-bag", "info", file},
                                                    {"vpf-replay", file, "--domain", "123"},
                                                    {"vpf-bag", "recover", file, file + ".fixed"}}) {
      std::string err;
      const int code = run_to_end(command[0], {command.begin() + 1, command.end()}, &err);
      EXPECT_EQ(code, 1) << command[0] << " " << file << "\n" << err;
      EXPECT_NE(err.find(file), std::string::npos) << err;
      EXPECT_EQ(lines(err), 1u) << err;
    }
  }
  std::filesystem::remove(empty);
  std::filesystem::remove(text);
}

TEST(RecorderBadInput, TruncatedRecordingIsRefusedByReplayAndRepairedByRecover) {
  const std::string good = temp_file("good.mcap"), cut = temp_file("cut.mcap"), fixed = temp_file("fixed.mcap");
  {
    // Paced and flushed often, so the recording holds several chunks.
    ChildProcess recorder("vpf-record", {"-o", good, "--domain", "123", "--quiet", "--flush-interval", "0.1"});
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    ASSERT_EQ(run_to_end("vpf-sim", {"--path", "test", "--domain", "123", "--quiet", "--rate-hz", "300"}), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    recorder.signal(SIGINT);
    ASSERT_EQ(recorder.wait(std::chrono::seconds(30)), 0);
  }
  const auto size = std::filesystem::file_size(good);
  std::filesystem::copy_file(good, cut);
  std::filesystem::resize_file(cut, size * 2 / 3);
  std::string err;
  EXPECT_EQ(run_to_end("vpf-replay", {cut, "--domain", "123", "--wait-subscribers", "0"}, &err), 1);
  EXPECT_NE(err.find(cut), std::string::npos) << err;
  EXPECT_EQ(run_to_end("vpf-bag", {"recover", cut, fixed}, &err), 0) << err;
  const auto kept = read_recording(fixed);
  EXPECT_GT(kept.size(), 0u);
  EXPECT_LT(kept.size(), read_recording(good).size());
  for (const auto& f : {good, cut, fixed}) std::filesystem::remove(f);
}

TEST(RecorderBadInput, UnknownTopicAndBadFlagsAreUsageErrors) {
  std::string err;
  EXPECT_EQ(run_to_end("vpf-record", {"-o", temp_file("x.mcap"), "--topics", "vpf/nope", "--domain", "123"}, &err), 2);
  EXPECT_NE(err.find("unknown topic 'vpf/nope'"), std::string::npos) << err;
  EXPECT_NE(err.find("vpf/observation"), std::string::npos) << err;  // lists the known ones
  EXPECT_EQ(run_to_end("vpf-record", {"--domain", "123"}, &err), 2);
  EXPECT_NE(err.find("-o RUN.mcap"), std::string::npos) << err;
  EXPECT_EQ(run_to_end("vpf-record", {"-o", temp_file("y.mcap"), "--compression", "rar"}, &err), 2);
  EXPECT_EQ(run_to_end("vpf-replay", {}, &err), 2);
  EXPECT_EQ(run_to_end("vpf-bag", {"frobnicate", "x.mcap"}, &err), 2);
}

TEST(RecorderBadInput, WritingToDevFullIsAClearError) {
  // /dev/full fails every write with ENOSPC, like a full disk.
  std::string err;
  const int code = run_to_end("vpf-record", {"-o", "/dev/full", "--domain", "123", "--duration", "2"}, &err);
  EXPECT_EQ(code, 1) << err;
  EXPECT_NE(err.find("/dev/full"), std::string::npos) << err;
  EXPECT_NE(err.find("No space left on device"), std::string::npos) << err;
}

TEST(RecorderBadInput, FullTmpfsStopsWithAnErrorAndFlushedDataSurvives) {
  // A real full disk: a 1 MiB tmpfs in a private mount namespace (needs root, as CI has). It
  // holds a few flushes (0.2 s of 50 Hz observations with their Foxglove views, ~250 KB each,
  // and the schemas) before it fills: 400 KiB once filled before the first flush.
  // The partial recording is copied out before the namespace (and its tmpfs) goes away.
  const std::string mount_dir = temp_file("smallfs"), copied = temp_file("full_disk.mcap"),
                    fixed = temp_file("full_disk_fixed.mcap");
  std::filesystem::create_directories(mount_dir);
  const std::string script = "mount -t tmpfs -o size=1m tmpfs " + mount_dir + " || exit 99; " + VPF_BIN_DIR +
                             "/vpf-record -o " + mount_dir + "/run.mcap --domain 126 --flush-interval 0.2; rc=$?; " +
                             "cp " + mount_dir + "/run.mcap " + copied + "; exit $rc";
  ChildProcess recorder("/usr/bin/unshare", {"-m", "/bin/bash", "-c", script});
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ChildProcess sim("vpf-sim", {"--path", "test", "--episodes", "20", "--domain", "126", "--quiet", "--rate-hz", "50"});
  const int code = recorder.wait(std::chrono::seconds(60));
  ASSERT_NE(code, 99) << "could not mount a tmpfs (this test needs root): " << recorder.stderr_text();
  EXPECT_EQ(code, 1) << recorder.stderr_text();
  EXPECT_NE(recorder.stderr_text().find("run.mcap"), std::string::npos) << recorder.stderr_text();
  EXPECT_NE(recorder.stderr_text().find("No space left on device"), std::string::npos) << recorder.stderr_text();
  sim.signal(SIGINT);
  sim.wait(std::chrono::seconds(20));
  std::string err;
  ASSERT_EQ(run_to_end("vpf-bag", {"recover", copied, fixed}, &err), 0) << err;
  EXPECT_GT(read_recording(fixed).size(), 10u);  // what was flushed before the disk filled
  for (const auto& f : {copied, fixed}) std::filesystem::remove(f);
  std::filesystem::remove(mount_dir);
}

}  // namespace
}  // namespace vpf::testing
