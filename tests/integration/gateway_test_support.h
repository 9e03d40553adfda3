#pragma once
// Running a real `vpf-gateway` process against the in-project RSI controller emulator,
// and driving it over DDS like a trainer does.

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <regex>
#include <string>
#include <thread>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pipeline/cpu_features.h"
#include "pipeline/json.h"
#include "pipeline/reader.h"
#include "pipeline/writer.h"
#include "robot_gateway/rsi/rsi_emulator.h"
#include "tests/integration/child_process.h"
#include "tests/integration/dds_test_support.h"

namespace vpf::testing {

inline std::string gateway_temp_file(const std::string& name) {
  return ::testing::TempDir() + "vpf_gateway_" + std::to_string(getpid()) + "_" + name;
}

// A camera picture for the gateway: the paper's workbench gray with a dark red line.
inline std::string write_camera_image() {
  const std::string file = gateway_temp_file("camera.png");
  cv::Mat image(480, 640, CV_8UC3, cv::Scalar(0xAA, 0x99, 0x8C));  // BGR of #8C99AA
  cv::line(image, {320, 0}, {320, 479}, cv::Scalar(0x29, 0x28, 0x78), 24);
  cv::imwrite(file, image);
  return file;
}

// gateway.yaml with the given RSI port and extra YAML sections appended.
inline std::string write_gateway_config(const std::string& name, int port, const std::string& extra_yaml) {
  const std::string file = gateway_temp_file(name + ".yaml");
  std::ofstream(file) << "rsi:\n  listen_address: 127.0.0.1\n  port: " << port << "\n" << extra_yaml;
  return file;
}

// A number (or a boolean, as 0/1) in the gateway's --summary-json, which must parse: "steps",
// or a member of an object, "dropped.malformed".
inline double summary_value(const std::string& json, const std::string& key) {
  const Json doc = parse_json(json, "--summary-json");
  const Json* value = &doc;
  for (size_t start = 0; value != nullptr;) {
    const size_t dot = key.find('.', start);
    const std::string name = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    value = value->is_object() && value->contains(name) ? &(*value)[name] : nullptr;
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (value == nullptr || !(value->is_number() || value->is_boolean())) {
    ADD_FAILURE() << "no number " << key << " in " << json;
    return -1;
  }
  return value->is_boolean() ? (value->get<bool>() ? 1 : 0) : value->get<double>();
}

inline std::string read_text(const std::string& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// What a gateway logs once its RSI socket is open.
constexpr const char* kRsiOpen = "RSI on udp";

// Starts a gateway and waits until its RSI socket is open.
inline std::unique_ptr<ChildProcess> start_gateway(const std::string& config, uint32_t domain,
                                                   const std::string& summary_json,
                                                   std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"--config", config,           "--domain",  std::to_string(domain),
                                   "--quiet",  "--summary-json", summary_json};
  args.insert(args.end(), extra.begin(), extra.end());
  auto gateway = std::make_unique<ChildProcess>("vpf-gateway", args);
  EXPECT_TRUE(gateway->wait_for_stderr(kRsiOpen, std::chrono::seconds(5))) << gateway->stderr_text();
  return gateway;
}

inline gateway::EmulatorConfig emulator_for(int port) {
  gateway::EmulatorConfig c;
  c.port = static_cast<std::uint16_t>(port);
  c.start_tcp = {500, 0, 800, 0, 90, 0};  // tool down (A 0 B 90 C 0), A = 0: image up = +x? see gateway docs
  c.realtime_priority = 70;               // the real controller's cycle is hard real-time
  return c;
}

// The emulator on its own thread for `cycles` cycles.
class EmulatorThread {
 public:
  EmulatorThread(const gateway::EmulatorConfig& config, std::uint64_t cycles)
      : emulator_(config), thread_([this, cycles] { stats_ = emulator_.run(cycles); }) {}
  ~EmulatorThread() { join(); }
  const gateway::EmulatorStats& join() {
    if (thread_.joinable()) thread_.join();
    return stats_;
  }
  void stop() { emulator_.stop(); }
  const gateway::CartesianPose& tcp() const { return emulator_.tcp(); }

 private:
  gateway::RsiEmulator emulator_;
  gateway::EmulatorStats stats_;
  std::thread thread_;
};

// A trainer's side of the env protocol.
class EnvDriver {
 public:
  explicit EnvDriver(Participant& p) : commands_(p), actions_(p), observations_(p), results_(p), episodes_(p) {}

  void reset(uint32_t max_steps = 0) {
    msg::EnvCommand c;
    c.env_id(0);
    c.kind(msg::COMMAND_RESET);
    c.direction(1);
    c.max_steps(max_steps);
    commands_.write(c);
  }
  void close() {
    msg::EnvCommand c;
    c.env_id(0);
    c.kind(msg::COMMAND_CLOSE);
    commands_.write(c);
  }
  bool next_observation(Sample<msg::Observation>& out, std::chrono::milliseconds timeout) {
    return observations_.take_one(out, timeout);
  }
  void act(const msg::StepKey& key, double dx_m, double dy_m, msg::ActionFrame frame = msg::FRAME_WORKBENCH) {
    msg::Action a;
    a.key(key);
    a.dx_m(dx_m);
    a.dy_m(dy_m);
    a.frame(frame);
    a.source(msg::SOURCE_POLICY);
    actions_.write(a);
  }
  bool next_result(Sample<msg::StepResult>& out, std::chrono::milliseconds timeout) {
    return results_.take_one(out, timeout);
  }
  bool wait_for_gateway(std::chrono::milliseconds timeout) { return commands_.wait_for_readers(1, timeout); }

 private:
  Writer<msg::EnvCommand> commands_;
  Writer<msg::Action> actions_;
  Reader<msg::Observation> observations_;
  Reader<msg::StepResult> results_;
  Reader<msg::Episode> episodes_;
};

}  // namespace vpf::testing
