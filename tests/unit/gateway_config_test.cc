// gateway.yaml: the shipped example loads with the documented defaults; every kind of
// mistake is one InputError naming the file, the line and the key.
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "pipeline/errors.h"
#include "robot_gateway/gateway/gateway_config.h"

namespace vpf::gateway {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_gateway_config(yaml, "g.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GatewayConfig, ShippedExampleLoadsWithTheDocumentedDefaults) {
  const GatewayConfig c = load_gateway_config(std::string(VPF_SOURCE_DIR) + "/robot_gateway/config/gateway.yaml");
  EXPECT_EQ(c.rsi.port, 49152);
  EXPECT_EQ(c.rsi.sen_type, "ImFree");
  EXPECT_DOUBLE_EQ(c.limits.cycle_s, 0.004);
  EXPECT_DOUBLE_EQ(c.limits.max_speed_m_s, 0.25);
  EXPECT_DOUBLE_EQ(c.limits.box.x_min_mm, -1000);
  EXPECT_EQ(c.camera.source, "none");
  EXPECT_TRUE(c.env.path.empty());
  EXPECT_FALSE(c.power.axis_torque_nm_per_a.has_value());
  EXPECT_EQ(c.env.heading, "fixed");
  EXPECT_EQ(c.env.motion, "settle") << "the paper's robot: each step waits for the arm";
  EXPECT_DOUBLE_EQ(c.env.control_step_s, 0.032) << "vpf sim's control step, for env.motion stream";
  EXPECT_NEAR(c.env.max_turn_per_step_deg, 4.0 * 0.032 * 180 / M_PI, 1e-3) << "vpf sim's --max-turn x control step";
  EXPECT_DOUBLE_EQ(c.limits.max_turn_deg_s, 90);
  EXPECT_DOUBLE_EQ(c.limits.a_min_deg, -360);
  EXPECT_DOUBLE_EQ(c.camera.footprint_mm, 96) << "vpf sim's --camera-footprint";
  EXPECT_DOUBLE_EQ(c.camera.frame_timeout_s, 1.0);
  EXPECT_EQ(c.env.robot, "kr6r900");
}

// The shipped configs are rows of the one cell table (robot_gateway/rsi/kr6_cell.h) that
// `vpf sim --realism kr6-rsi | kr6-rsi-stream` simulates: the two cannot drift apart.
void expect_cell(const GatewayConfig& c, const CellParameters& cell, const std::string& file) {
  EXPECT_EQ(c.env.motion, std::string(motion_mode_name(cell.motion))) << file;
  EXPECT_DOUBLE_EQ(c.limits.cycle_s, cell.rsi_cycle_s) << file;
  EXPECT_DOUBLE_EQ(c.limits.max_speed_m_s, cell.max_speed_m_s) << file;
  EXPECT_DOUBLE_EQ(c.limits.max_accel_m_s2, cell.max_accel_m_s2) << file;
  EXPECT_DOUBLE_EQ(c.limits.max_turn_deg_s, cell.max_turn_deg_s) << file;
  EXPECT_DOUBLE_EQ(c.limits.max_turn_accel_deg_s2, cell.max_turn_accel_deg_s2) << file;
  EXPECT_DOUBLE_EQ(c.env.settle_speed_m_s, cell.settle_speed_m_s) << file;
  EXPECT_DOUBLE_EQ(c.env.settle_distance_m, cell.settle_distance_m) << file;
  EXPECT_DOUBLE_EQ(c.env.settle_turn_deg, cell.settle_turn_deg) << file;
  EXPECT_DOUBLE_EQ(c.env.step_timeout_s, cell.step_timeout_s) << file;
  EXPECT_DOUBLE_EQ(c.env.control_step_s, cell.control_step_s) << file;
}

TEST(GatewayConfig, TheShippedConfigsAndTheDefaultsAreTheKr6CellTable) {
  expect_cell(GatewayConfig{}, kKr6RsiSettle, "the defaults");
  for (const auto& [file, cell] : {std::pair{"gateway.yaml", kKr6RsiSettle}, {"gateway_stream.yaml", kKr6RsiStream}}) {
    const std::string path = std::string(VPF_SOURCE_DIR) + "/robot_gateway/config/" + file;
    expect_cell(load_gateway_config(path), cell, file);
  }
}

TEST(GatewayConfig, ACameraOverDdsWithItsFootprintAndTimeout) {
  const GatewayConfig c = parse_gateway_config(
      "camera: {source: dds, footprint_mm: 120, frame_timeout_s: 0.25}\nenv: {robot: kr16}\n", "g.yaml");
  EXPECT_EQ(c.camera.source, "dds");
  EXPECT_DOUBLE_EQ(c.camera.footprint_mm, 120);
  EXPECT_DOUBLE_EQ(c.camera.frame_timeout_s, 0.25);
  EXPECT_EQ(c.env.robot, "kr16");
  EXPECT_TRUE(parse_gateway_config("", "g.yaml").env.move_to_start) << "a reset drives to the path's start";
  EXPECT_FALSE(parse_gateway_config("env: {move_to_start: false}\n", "g.yaml").env.move_to_start);
  EXPECT_NE(error_of("env: {move_to_start: maybe}\n").find("true or false"), std::string::npos);
  EXPECT_NE(error_of("camera: {frame_timeout_s: 0}\n").find("frame_timeout_s"), std::string::npos);
  EXPECT_NE(error_of("camera: {footprint_mm: -5}\n").find("footprint_mm"), std::string::npos);
}

TEST(GatewayConfig, ReadsEverySection) {
  const GatewayConfig c = parse_gateway_config(
      "rsi: {port: 50000, cycle_ms: 12, sen_type: Vpf, realtime_priority: 80, cpu: 1}\n"
      "limits:\n  max_speed_m_s: 2.0\n  workspace_mm: {x: [100, 900], y: [-300, 300], z: [500, 900]}\n"
      "camera: {source: /dev/video2, fps: 15, yaw_offset_deg: 90}\n"
      "env: {env_id: 3, path: test, workbench_origin_mm: [400, -380], max_steps: 200, heading: follow,\n"
      "      max_turn_per_step_deg: 5}\n"
      "motor_power: {axis_torque_nm_per_a: [1, 2, 3, 4, 5, 6]}\nstate_every_cycles: 5\n",
      "g.yaml");
  EXPECT_EQ(c.rsi.port, 50000);
  EXPECT_DOUBLE_EQ(c.limits.cycle_s, 0.012);
  EXPECT_EQ(c.rsi.realtime_priority, 80);
  EXPECT_DOUBLE_EQ(c.limits.max_speed_m_s, 2.0);
  EXPECT_DOUBLE_EQ(c.limits.box.y_max_mm, 300);
  EXPECT_EQ(c.camera.source, "/dev/video2");
  EXPECT_EQ(c.env.env_id, 3u);
  EXPECT_DOUBLE_EQ(c.env.workbench_origin_mm[1], -380);
  ASSERT_TRUE(c.power.axis_torque_nm_per_a.has_value());
  EXPECT_DOUBLE_EQ((*c.power.axis_torque_nm_per_a)[5], 6);
  EXPECT_EQ(c.state_every_cycles, 5u);
  EXPECT_EQ(c.env.heading, "follow");
  EXPECT_DOUBLE_EQ(c.env.max_turn_per_step_deg, 5);
}

TEST(GatewayConfig, MistakesNameTheFileLineAndKey) {
  EXPECT_EQ(error_of("limits:\n  max_sped_m_s: 1\n"), "g.yaml:2: limits: unknown key 'max_sped_m_s'");
  EXPECT_EQ(error_of("limits:\n  max_speed_m_s: 3\n"), "g.yaml:2: limits: max_speed_m_s: 3 is outside [1e-06, 2]");
  EXPECT_EQ(error_of("rsi:\n  port: 70000\n"), "g.yaml:2: rsi: port: must be 1..65535");
  EXPECT_EQ(error_of("rsi:\n  port: 1\n  port: 2\n"), "g.yaml:3: rsi: key 'port' given twice");
  EXPECT_EQ(error_of("env:\n  env_id: -3\n"), "g.yaml:2: env: env_id: '-3' is not a valid integer");
  EXPECT_EQ(error_of("camera:\n  fps: fast\n"), "g.yaml:2: camera: fps: 'fast' is not a number");
  EXPECT_EQ(error_of("limits:\n  workspace_mm:\n    x: [1, 2, 3]\n"),
            "g.yaml:3: limits.workspace_mm: x: needs a list of 2 numbers");
  EXPECT_NE(error_of("limits:\n  workspace_mm:\n    x: [900, 100]\n").find("x_min_mm < x_max_mm"), std::string::npos);
  EXPECT_NE(error_of("rsi: [1,\n").find("g.yaml:"), std::string::npos);
  EXPECT_EQ(error_of("rsi: 5\n"), "g.yaml:1: rsi: must be a mapping of keys");
  EXPECT_EQ(error_of("rsi:\n  sen_type: 'a\"b'\n"),
            "g.yaml: rsi.sen_type: must be a plain name (it goes into <Sen Type=\"...\">)");
  EXPECT_EQ(error_of("state_every_cycles: 0\n"), "g.yaml:1: top level: state_every_cycles: must be >= 1");
  EXPECT_EQ(error_of("env:\n  heading: sideways\n"), "g.yaml:2: env: heading: must be fixed, follow or action");
  EXPECT_EQ(error_of("env:\n  motion: streaming\n"), "g.yaml:2: env: motion: must be settle or stream");
  EXPECT_NE(error_of("env:\n  control_step_s: 0.001\n").find("control_step_s"), std::string::npos);
  EXPECT_NE(error_of("limits:\n  a_range_deg: [30, -30]\n").find("a_min_deg < a_max_deg"), std::string::npos);
}

TEST(GatewayConfig, MissingFileIsNamed) {
  try {
    load_gateway_config("/nonexistent/gateway.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/gateway.yaml: cannot open the gateway config");
  }
}

}  // namespace
}  // namespace vpf::gateway
