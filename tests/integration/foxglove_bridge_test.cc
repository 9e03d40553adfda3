// vpf bridge serves the live vpf topics over the Foxglove WebSocket protocol: a client
// built of Foxglove's own npm packages (@foxglove/ws-protocol, omgidl parser and CDR
// reader; tests/mcap_js/check_bridge.mjs) subscribes while `vpf sim` runs and decodes the
// camera image, the TCP transform and a raw vpf topic against the advertised schemas.
// DDS domains: 225, 226.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <thread>

#include "pipeline/json.h"
#include "recorder/mcap/testing/mcap_js_checker.h"
#include "tests/integration/child_process.h"
#include "tests/integration/first_message_json.h"

namespace vpf::testing {
namespace {

std::string node_program() {
  const mcap::Shell which = mcap::run("command -v node");
  std::string path = which.output.substr(0, which.output.find('\n'));
  return path;
}

// The port a `--port 0` bridge printed ("serving ws://127.0.0.1:PORT"), or 0.
int served_port(ChildProcess& bridge) {
  if (!bridge.wait_for_stderr("serving ws://127.0.0.1:", std::chrono::seconds(20))) return 0;
  std::smatch match;
  const std::string text = bridge.stderr_text();
  if (!std::regex_search(text, match, std::regex("ws://127\\.0\\.0\\.1:([0-9]+)"))) return 0;
  return std::stoi(match[1]);
}

TEST(FoxgloveBridge, AFoxgloveClientReceivesTheLiveCameraTransformAndVpfTopicsDecoded) {
  const std::string client_script = mcap::prepare_checker();
  ASSERT_FALSE(client_script.empty());
  const std::string script = std::filesystem::path(client_script).parent_path() / "check_bridge.mjs";
  ChildProcess bridge("vpf-bridge",
                      {"--port", "0", "--address", "127.0.0.1", "--domain", "225", "--status-interval", "0"});
  const int port = served_port(bridge);
  ASSERT_GT(port, 0) << bridge.stderr_text();
  ChildProcess client(node_program(),
                      {script, "ws://127.0.0.1:" + std::to_string(port), "--topic", "foxglove/env0/camera", "--topic",
                       "foxglove/env0/tf", "--topic", "vpf/action", "--count", "40", "--timeout-s", "60"});
  ASSERT_TRUE(client.wait_for_stdout("server vpf bridge, subprotocol foxglove.websocket.v1", std::chrono::seconds(20)))
      << client.stdout_text() << client.stderr_text();
  // Several episodes at a modest rate: the camera channels are advertised at the first
  // observation, and the client subscribes a moment later.
  ASSERT_EQ(
      run_to_end("vpf-sim", {"--path", "test", "--episodes", "3", "--rate-hz", "200", "--domain", "225", "--quiet"}),
      0);
  ASSERT_EQ(client.wait(std::chrono::seconds(30)), 0) << client.stdout_text() << client.stderr_text();
  const std::string out = client.stdout_text();
  EXPECT_NE(out.find("topic foxglove/env0/camera schema foxglove::RawImage"), std::string::npos) << out;
  EXPECT_NE(out.find("topic foxglove/env0/tf schema foxglove::FrameTransform"), std::string::npos) << out;
  EXPECT_NE(out.find("topic vpf/action schema vpf::msg::Action"), std::string::npos) << out;
  const Json image = first_message(out, "foxglove/env0/camera");
  EXPECT_EQ(image["width"], 64);
  EXPECT_EQ(image["height"], 64);
  EXPECT_EQ(image["encoding"], "rgb8");
  EXPECT_EQ(image["frame_id"], "env0/camera");
  EXPECT_EQ(image["data"]["length"], 12288);
  EXPECT_GT(image["data"]["sum"].get<int64_t>(), 0) << "a black image";
  const Json tcp = first_message(out, "foxglove/env0/tf");
  EXPECT_EQ(tcp["parent_frame_id"], "workbench");
  EXPECT_EQ(tcp["child_frame_id"], "env0/tcp");
  EXPECT_GT(tcp["translation"]["z"].get<double>(), 0.0) << "the camera is above the bench";
  const Json action = first_message(out, "vpf/action");
  EXPECT_EQ(action["key"]["env_id"], 0);

  bridge.signal(SIGINT);
  ASSERT_EQ(bridge.wait(std::chrono::seconds(20)), 0) << bridge.stderr_text();
  EXPECT_NE(bridge.stdout_text().find("1 client(s) served"), std::string::npos) << bridge.stdout_text();
}

// A client that stops reading loses messages; the publishers and the other clients do not
// notice: the sim runs its episodes at full speed and a second client gets every topic.
TEST(FoxgloveBridge, AStalledClientLosesMessagesWithoutSlowingTheSimOrTheOtherClient) {
  const std::string client_script = mcap::prepare_checker();
  ASSERT_FALSE(client_script.empty());
  const std::string script = std::filesystem::path(client_script).parent_path() / "check_bridge.mjs";
  ChildProcess bridge("vpf-bridge", {"--port", "0", "--address", "127.0.0.1", "--domain", "226", "--client-queue",
                                     "0.2", "--status-interval", "0"});
  const int port = served_port(bridge);
  ASSERT_GT(port, 0) << bridge.stderr_text();
  const std::string url = "ws://127.0.0.1:" + std::to_string(port);
  ChildProcess stalled(node_program(), {script, url, "--topic", "vpf/observation", "--stall-s", "40"});
  ChildProcess healthy(node_program(), {script, url, "--topic", "vpf/action", "--count", "200", "--timeout-s", "60"});
  ASSERT_TRUE(healthy.wait_for_stdout("server vpf bridge", std::chrono::seconds(20))) << healthy.stderr_text();
  ASSERT_TRUE(stalled.wait_for_stdout("stalled", std::chrono::seconds(20))) << stalled.stderr_text();
  std::string err, out;
  // 10 episodes: 18 MB of images, more than the kernel's socket buffers and the 0.2 MB queue hold.
  ASSERT_EQ(run_to_end("vpf-sim", {"--path", "test", "--episodes", "10", "--domain", "226"}, &err, &out,
                       std::chrono::seconds(60)),
            0)
      << err;
  ASSERT_EQ(healthy.wait(std::chrono::seconds(30)), 0) << healthy.stdout_text() << healthy.stderr_text();
  bridge.signal(SIGINT);
  ASSERT_EQ(bridge.wait(std::chrono::seconds(20)), 0) << bridge.stderr_text();
  std::smatch dropped;
  const std::string summary = bridge.stdout_text();
  ASSERT_TRUE(std::regex_search(summary, dropped, std::regex("([0-9]+) dropped"))) << summary;
  EXPECT_GT(std::stoll(dropped[1]), 0) << "the stalled client's 0.2 MB queue never filled: " << summary;
  EXPECT_NE(bridge.stderr_text().find("reads more slowly than the data comes"), std::string::npos)
      << bridge.stderr_text();
}

TEST(FoxgloveBridge, BadClientsGetClearErrorsAndABusyPortIsOneErrorLine) {
  const std::string client_script = mcap::prepare_checker();
  ASSERT_FALSE(client_script.empty());
  const std::string script = std::filesystem::path(client_script).parent_path() / "check_bridge.mjs";
  ChildProcess bridge("vpf-bridge",
                      {"--port", "0", "--address", "127.0.0.1", "--domain", "226", "--status-interval", "0"});
  const int port = served_port(bridge);
  ASSERT_GT(port, 0) << bridge.stderr_text();
  // Refused without the subprotocol; not JSON, an unknown channel, a malformed subscribe
  // and an unsupported op each get a status; the connection survives them all.
  std::string err, out;
  ASSERT_EQ(
      run_to_end(node_program(), {script, "ws://127.0.0.1:" + std::to_string(port), "--probe-errors"}, &err, &out), 0)
      << out << err;
  EXPECT_NE(out.find("without the subprotocol: HTTP 400"), std::string::npos) << out;
  EXPECT_NE(out.find("no channel 999999"), std::string::npos) << out;
  EXPECT_TRUE(bridge.running()) << bridge.stderr_text();

  // A second bridge on the same port: one clear line, exit 1.
  EXPECT_EQ(
      run_to_end("vpf-bridge", {"--port", std::to_string(port), "--address", "127.0.0.1", "--domain", "226"}, &err), 1);
  EXPECT_NE(err.find("cannot serve WebSocket clients at 127.0.0.1:" + std::to_string(port)), std::string::npos) << err;
  EXPECT_EQ(run_to_end("vpf-bridge", {"--port", "70000"}, &err), 2);
  EXPECT_NE(err.find("--port"), std::string::npos) << err;
  bridge.signal(SIGINT);
  EXPECT_EQ(bridge.wait(std::chrono::seconds(20)), 0) << bridge.stderr_text();
}

}  // namespace
}  // namespace vpf::testing
