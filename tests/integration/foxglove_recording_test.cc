// vpf record writes Foxglove's view of every observation beside the raw vpf topics: a
// foxglove::RawImage (the camera) and foxglove::FrameTransforms (TCP pose, camera mount),
// which Foxglove's own npm decoders (@foxglove/omgidl-parser, -serialization) must read
// back as exactly what the sim published. DDS domains: 223, 224.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numeric>
#include <thread>

#include "pipeline/json.h"
#include "recorder/mcap/mcap_reader.h"
#include "recorder/mcap/testing/mcap_js_checker.h"
#include "recorder/observation_decoder.h"
#include "tests/integration/child_process.h"
#include "tests/integration/first_message_json.h"
#include "tests/integration/recording_test_support.h"

namespace vpf::testing {
namespace {

void record_one_test_path_episode(const std::string& file, const std::string& domain,
                                  const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"-o", file, "--domain", domain, "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  ChildProcess recorder("vpf-record", args);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // subscribed before the data flows
  ASSERT_EQ(run_to_end("vpf-sim", {"--path", "test", "--episodes", "1", "--domain", domain, "--quiet"}), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  recorder.signal(SIGINT);
  ASSERT_EQ(recorder.wait(std::chrono::seconds(30)), 0) << recorder.stderr_text();
}

TEST(FoxgloveRecording, EveryObservationIsACameraImageAndATcpTransformThatFoxgloveDecodes) {
  const std::string file = temp_file("foxglove.mcap");
  record_one_test_path_episode(file, "223");
  const auto samples = read_recording(file);
  const auto observations = payloads(samples, "vpf/observation");
  ASSERT_EQ(observations.size(), 145u);
  EXPECT_EQ(payloads(samples, "foxglove/env0/camera").size(), 145u);
  EXPECT_EQ(payloads(samples, "foxglove/env0/tf").size(), 2u * 145u);  // TCP pose and camera mount
  mcap::McapReader reader(file);
  std::map<std::string, std::string> schema_of;
  for (const auto& [id, channel] : reader.channels())
    schema_of[channel.topic] = reader.schemas().at(channel.schema_id).name;
  EXPECT_EQ(schema_of["foxglove/env0/camera"], "foxglove::RawImage");
  EXPECT_EQ(schema_of["foxglove/env0/tf"], "foxglove::FrameTransform");

  // Foxglove's decoders, on every message of every channel (vpf's own topics included).
  const std::string checker = mcap::prepare_checker();
  ASSERT_FALSE(checker.empty());
  const mcap::Shell check = mcap::run("node '" + checker + "' '" + file +
                                      "' --first-json foxglove/env0/camera --first-json foxglove/env0/tf");
  ASSERT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("channel foxglove/env0/camera schema foxglove::RawImage: 145 messages decoded"),
            std::string::npos)
      << check.output;

  recorder::ObservationDecoder decoder;
  const msg::Observation* first = decoder.decode(observations[0].data(), observations[0].size());
  ASSERT_NE(first, nullptr);
  const Json image = first_message(check.output, "foxglove/env0/camera");
  EXPECT_EQ(image["width"], 64);
  EXPECT_EQ(image["height"], 64);
  EXPECT_EQ(image["step"], 192);
  EXPECT_EQ(image["encoding"], "rgb8");
  EXPECT_EQ(image["frame_id"], "env0/camera");
  EXPECT_EQ(image["data"]["length"], 12288);
  const auto& pixels = first->pixels();
  EXPECT_EQ(image["data"]["sum"], std::accumulate(pixels.begin(), pixels.end(), int64_t{0}));
  EXPECT_GT(image["timestamp"]["sec"].get<int64_t>(), 1'600'000'000) << "the DDS source time (wall clock)";

  const Json tcp = first_message(check.output, "foxglove/env0/tf");
  EXPECT_EQ(tcp["parent_frame_id"], "workbench");
  EXPECT_EQ(tcp["child_frame_id"], "env0/tcp");
  EXPECT_DOUBLE_EQ(tcp["translation"]["x"].get<double>(), first->tcp().x_m());
  EXPECT_DOUBLE_EQ(tcp["translation"]["y"].get<double>(), first->tcp().y_m());
  EXPECT_DOUBLE_EQ(tcp["translation"]["z"].get<double>(), first->tcp().z_m());
  const double yaw_rad = 2 * std::atan2(tcp["rotation"]["z"].get<double>(), tcp["rotation"]["w"].get<double>());
  EXPECT_NEAR(std::remainder(yaw_rad - first->tcp().yaw_rad(), 2 * M_PI), 0.0, 1e-9);
  std::filesystem::remove(file);
}

TEST(FoxgloveRecording, NoFoxgloveKeepsOnlyTheVpfTopicsAndReplaySkipsTheViewsQuietly) {
  const std::string plain = temp_file("plain.mcap"), with_views = temp_file("views.mcap");
  record_one_test_path_episode(plain, "224", {"--no-foxglove", "--topics", "vpf/observation"});
  const auto samples = read_recording(plain);
  EXPECT_EQ(payloads(samples, "vpf/observation").size(), 145u);
  EXPECT_EQ(samples.size(), 145u) << "--no-foxglove wrote more than the observations";

  record_one_test_path_episode(with_views, "224", {"--topics", "vpf/observation"});
  std::string err;
  ASSERT_EQ(run_to_end("vpf-replay", {with_views, "--max-speed", "--domain", "224", "--wait-subscribers", "0"}, &err),
            0)
      << err;
  EXPECT_EQ(err.find("skipping channel"), std::string::npos) << err;

  std::string out;
  ASSERT_EQ(run_to_end("vpf-record", {"-o", plain, "--foxglove", "--no-foxglove"}, &err, &out), 2);
  EXPECT_NE(err.find("not both"), std::string::npos) << err;
  std::filesystem::remove(plain);
  std::filesystem::remove(with_views);
}

}  // namespace
}  // namespace vpf::testing
