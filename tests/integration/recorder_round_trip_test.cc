// sim --mode expert -> vpf record -> vpf replay -> vpf record again: the same messages,
// byte for byte, in the same order, none missing. Then `vpf bag info` describes it.
// DDS domains: 120 (first recording), 121 (replay and second recording); 124, 125.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <thread>

#include "pipeline/json.h"
#include "recorder/mcap/testing/mcap_js_checker.h"
#include "tests/integration/child_process.h"
#include "tests/integration/recording_test_support.h"

namespace vpf::testing {
namespace {

const std::vector<std::string> kDataTopics = {"vpf/observation", "vpf/action", "vpf/step_result", "vpf/robot_state",
                                              "vpf/episode"};

void record_while(const std::string& file, const std::string& domain, const std::vector<std::string>& extra,
                  const std::function<void()>& publish) {
  std::vector<std::string> args = {"-o", file, "--domain", domain, "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  ChildProcess recorder("vpf-record", args);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // subscribed before the data flows
  publish();
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));  // the last samples arrive
  recorder.signal(SIGINT);
  ASSERT_EQ(recorder.wait(std::chrono::seconds(30)), 0) << recorder.stderr_text();
}

TEST(RecorderRoundTrip, RecordReplayRecordIsByteIdentical) {
  const std::string first = temp_file("first.mcap"), second = temp_file("second.mcap");
  record_while(first, "120", {"--compression", "zstd"}, [] {
    ASSERT_EQ(run_to_end("vpf-sim",
                         {"--path", "test", "--episodes", "2", "--direction", "both", "--domain", "120", "--quiet"}),
              0);
  });
  record_while(second, "121", {}, [&] {
    std::string err;
    ASSERT_EQ(run_to_end("vpf-replay", {first, "--max-speed", "--domain", "121", "--quiet"}, &err), 0) << err;
  });

  const auto a = read_recording(first), b = read_recording(second);
  for (const auto& topic : kDataTopics) {
    const auto pa = payloads(a, topic), pb = payloads(b, topic);
    EXPECT_EQ(pa.size(), pb.size()) << topic;
    EXPECT_TRUE(pa == pb) << topic << ": payloads differ";
  }
  EXPECT_EQ(payloads(a, "vpf/observation").size(), 2u * 145u);
  // Sequence numbers of the first recording are the sim's own: 1..N, none skipped.
  uint32_t expected = 1;
  for (const auto& s : a)
    if (s.topic == "vpf/observation") {
      EXPECT_EQ(s.sequence, expected++);
    }

  std::string out, err;
  ASSERT_EQ(run_to_end("vpf-bag", {"info", first, "--json"}, &err, &out), 0) << err;
  const Json info = parse_json(out, "vpf bag info --json");
  const Json observation{{"topic", "vpf/observation"},
                         {"type", "vpf::msg::Observation"},
                         {"schema_encoding", "omgidl"},
                         {"message_encoding", "cdr"},
                         {"messages", 290}};
  EXPECT_NE(std::find(info["topics"].begin(), info["topics"].end(), observation), info["topics"].end()) << out;
  EXPECT_GT(info["compression"].value("zstd", 0), 0) << out;
  ASSERT_FALSE(info["episodes"].empty()) << out;
  EXPECT_EQ(info["episodes"].back()["path"], "test") << out;
  EXPECT_EQ(info["episodes"].back()["direction"], "-x") << out;
  bool has_revision = false;
  for (const auto& [name, entries] : info["metadata"].items()) has_revision |= entries.contains("git_revision");
  EXPECT_TRUE(has_revision) << out;

  // A reader nobody on this project wrote: @mcap/core (indexed reader, CRCs checked).
  const std::string checker = mcap::prepare_checker();
  ASSERT_FALSE(checker.empty());
  // Every data topic of the catalogue, written to or not, and the two Foxglove channels of env 0.
  const size_t channels = 12, messages = a.size();
  const mcap::Shell check =
      mcap::run("node '" + checker + "' '" + first + "' --expect-messages " + std::to_string(messages) +
                " --expect-channels " + std::to_string(channels) + " --expect-schemas " + std::to_string(channels));
  EXPECT_EQ(check.exit_code, 0) << check.output;
  std::filesystem::remove(first);
  std::filesystem::remove(second);
}

TEST(RecorderRoundTrip, ReplayOfOneEpisodeAndOneTopic) {
  const std::string file = temp_file("episodes.mcap"), part = temp_file("part.mcap");
  record_while(file, "124", {"--topics", "vpf/observation,vpf/episode"}, [] {
    ASSERT_EQ(run_to_end("vpf-sim", {"--path", "test", "--episodes", "2", "--domain", "124", "--quiet"}), 0);
  });
  record_while(part, "125", {}, [&] {
    std::string err;
    ASSERT_EQ(
        run_to_end("vpf-replay",
                   {file, "--max-speed", "--episode", "1", "--topics", "vpf/observation", "--domain", "125", "--quiet"},
                   &err),
        0)
        << err;
  });
  const auto all = payloads(read_recording(file), "vpf/observation");
  const auto replayed = read_recording(part);
  ASSERT_EQ(all.size(), 290u);
  const auto second_episode = std::vector<std::vector<uint8_t>>(all.begin() + 145, all.end());
  EXPECT_TRUE(payloads(replayed, "vpf/observation") == second_episode);
  EXPECT_TRUE(payloads(replayed, "vpf/action").empty());
  std::filesystem::remove(file);
  std::filesystem::remove(part);
}

}  // namespace
}  // namespace vpf::testing
