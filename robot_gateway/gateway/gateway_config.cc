#include "robot_gateway/gateway/gateway_config.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "pipeline/errors.h"

namespace vpf::gateway {
namespace {

// Reads one YAML map, remembering which keys were consumed so that leftovers (typos) fail.
class Section {
 public:
  Section(const YAML::Node& node, std::string name, const std::string& file)
      : node_(node), present_(given(node)), name_(std::move(name)), file_(file) {
    if (present_ && !node_.IsMap()) fail(node_, "must be a mapping of keys");
  }

  // A key written without a value (`path:`) counts as absent: the default stays.
  static bool given(const YAML::Node& n) { return n.IsDefined() && !n.IsNull(); }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    std::ostringstream out;
    out << file_ << ':' << (at.Mark().line + 1) << ": " << name_ << ": " << what;
    throw InputError(out.str());
  }

  YAML::Node take(const std::string& key) {
    used_.insert(key);
    if (!present_) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& map = node_;  // const lookup: never inserts the key
    return map[key];
  }

  template <typename T>
  void read(const std::string& key, T& value) {
    YAML::Node n = take(key);
    if (!given(n)) return;
    try {
      value = n.as<T>();
    } catch (const YAML::Exception&) {
      fail(n, key + ": '" + scalar_text(n) + "' is not a valid " + type_name<T>());
    }
  }

  void read_finite(const std::string& key, double& value, double min, double max) {
    YAML::Node n = take(key);
    if (!given(n)) return;
    read_node(n, key, value);
    if (!std::isfinite(value) || value < min || value > max) {
      std::ostringstream out;
      out << key << ": " << value << " is outside [" << min << ", " << max << "]";
      fail(n, out.str());
    }
  }

  // One of a few names; anything else (a number, a list, another name) fails with
  // "KEY: must be CHOICES_TEXT".
  void read_choice(const std::string& key, std::string& value, std::initializer_list<const char*> choices,
                   const char* choices_text) {
    YAML::Node n = take(key);
    if (!given(n)) return;
    std::string text;
    try {
      text = n.as<std::string>();
    } catch (const YAML::Exception&) {
    }
    if (std::none_of(choices.begin(), choices.end(), [&](const char* c) { return text == c; }))
      fail(n, key + ": must be " + choices_text);
    value = text;
  }

  template <size_t N>
  void read_array(const std::string& key, std::array<double, N>& out) {
    YAML::Node n = take(key);
    if (!given(n)) return;
    if (!n.IsSequence() || n.size() != N) fail(n, key + ": needs a list of " + std::to_string(N) + " numbers");
    for (size_t i = 0; i < N; ++i) {
      read_node(n[i], key, out[i]);
      if (!std::isfinite(out[i])) fail(n, key + ": values must be finite");
    }
  }

  Section child(const std::string& key) {
    return Section(take(key), name_ == "top level" ? key : name_ + "." + key, file_);
  }

  // Every key present must have been read.
  void finish() const {
    if (!present_) return;
    std::set<std::string> seen;
    for (const auto& entry : node_) {
      const auto key = entry.first.as<std::string>();
      if (!seen.insert(key).second) fail(entry.first, "key '" + key + "' given twice");
      if (!used_.count(key)) fail(entry.first, "unknown key '" + key + "'");
    }
  }

 private:
  void read_node(const YAML::Node& n, const std::string& key, double& value) const {
    try {
      value = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, key + ": '" + scalar_text(n) + "' is not a number");
    }
  }
  static std::string scalar_text(const YAML::Node& n) { return n.IsScalar() ? n.Scalar() : "(not a scalar)"; }
  template <typename T>
  static const char* type_name() {
    if constexpr (std::is_same_v<T, std::string>)
      return "text";
    else if constexpr (std::is_same_v<T, bool>)
      return "true or false";
    else if constexpr (std::is_integral_v<T>)
      return "integer";
    else
      return "number";
  }

  YAML::Node node_;
  bool present_;
  std::string name_;
  const std::string& file_;
  std::set<std::string> used_;
};

void read_rsi(Section s, GatewayConfig& c) {
  s.read("listen_address", c.rsi.listen_address);
  int port = c.rsi.port;
  s.read("port", port);
  if (port < 1 || port > 65535) s.fail(s.take("port"), "port: must be 1..65535");
  c.rsi.port = static_cast<std::uint16_t>(port);
  s.read("sen_type", c.rsi.sen_type);
  double cycle_ms = c.limits.cycle_s * 1e3;
  s.read_finite("cycle_ms", cycle_ms, 1, 100);
  c.limits.cycle_s = cycle_ms * 1e-3;
  s.read("realtime_priority", c.rsi.realtime_priority);
  if (c.rsi.realtime_priority < 0 || c.rsi.realtime_priority > 99)
    s.fail(s.take("realtime_priority"), "realtime_priority: must be 0 (off) .. 99");
  s.read("cpu", c.rsi.cpu);
  s.read("busy_poll_us", c.rsi.busy_poll_us);
  if (c.rsi.busy_poll_us < 0 || c.rsi.busy_poll_us > 5000)
    s.fail(s.take("busy_poll_us"), "busy_poll_us: must be 0 .. 5000");
  s.read_finite("controller_timeout_s", c.rsi.controller_timeout_s, 0.01, 60);
  s.finish();
}

void read_axis_range(Section& box, const std::string& axis, double& min_mm, double& max_mm) {
  std::array<double, 2> range{min_mm, max_mm};
  box.read_array(axis, range);
  min_mm = range[0];
  max_mm = range[1];
}

void read_limits(Section s, GatewayConfig& c) {
  s.read_finite("max_speed_m_s", c.limits.max_speed_m_s, 1e-6, 2.0);  // 2 m/s: the paper's LIN speed
  s.read_finite("max_accel_m_s2", c.limits.max_accel_m_s2, 1e-6, 50);
  s.read_finite("watchdog_s", c.limits.watchdog_s, 0.001, 10);
  Section box = s.child("workspace_mm");
  read_axis_range(box, "x", c.limits.box.x_min_mm, c.limits.box.x_max_mm);
  read_axis_range(box, "y", c.limits.box.y_min_mm, c.limits.box.y_max_mm);
  read_axis_range(box, "z", c.limits.box.z_min_mm, c.limits.box.z_max_mm);
  box.finish();
  s.read_finite("max_turn_deg_s", c.limits.max_turn_deg_s, 1e-3, 720);
  s.read_finite("max_turn_accel_deg_s2", c.limits.max_turn_accel_deg_s2, 1e-3, 1e5);
  std::array<double, 2> a_range{c.limits.a_min_deg, c.limits.a_max_deg};
  s.read_array("a_range_deg", a_range);
  c.limits.a_min_deg = a_range[0];
  c.limits.a_max_deg = a_range[1];
  s.finish();
}

void read_camera(Section s, GatewayConfig& c) {
  s.read("source", c.camera.source);
  s.read_finite("fps", c.camera.fps, 0.1, 1000);
  s.read_finite("yaw_offset_deg", c.camera.yaw_offset_deg, -360, 360);
  s.read_finite("footprint_mm", c.camera.footprint_mm, 1, 10000);
  s.read_finite("frame_timeout_s", c.camera.frame_timeout_s, 0.01, 600);
  s.finish();
}

void read_env(Section s, GatewayConfig& c) {
  s.read("env_id", c.env.env_id);
  s.read_finite("step_timeout_s", c.env.step_timeout_s, 0.01, 600);
  s.read_choice("motion", c.env.motion, {"settle", "stream"}, "settle or stream");
  s.read_finite("control_step_s", c.env.control_step_s, 0.004, 1);
  s.read_finite("settle_speed_m_s", c.env.settle_speed_m_s, 0, 1);
  s.read_finite("settle_distance_m", c.env.settle_distance_m, 0, 0.1);
  s.read("max_steps", c.env.max_steps);
  s.read("path", c.env.path);
  s.read_array("workbench_origin_mm", c.env.workbench_origin_mm);
  s.read_finite("off_track_m", c.env.off_track_m, 1e-4, 10);
  s.read("robot", c.env.robot);
  s.read("move_to_start", c.env.move_to_start);
  s.read_finite("approach_timeout_s", c.env.approach_timeout_s, 0.1, 3600);
  s.read_choice("heading", c.env.heading, {"fixed", "follow", "action"}, "fixed, follow or action");
  s.read_finite("max_turn_per_step_deg", c.env.max_turn_per_step_deg, 0, 180);
  s.read_finite("settle_turn_deg", c.env.settle_turn_deg, 0, 10);
  s.finish();
}

void read_power(Section s, GatewayConfig& c) {
  if (YAML::Node n = s.take("axis_torque_nm_per_a"); Section::given(n)) {
    std::array<double, 6> k{};
    if (!n.IsSequence() || n.size() != 6) s.fail(n, "axis_torque_nm_per_a: needs 6 numbers (A1..A6)");
    for (size_t i = 0; i < 6; ++i) {
      try {
        k[i] = n[i].as<double>();
      } catch (const YAML::Exception&) {
        s.fail(n, "axis_torque_nm_per_a: values must be numbers");
      }
      if (!std::isfinite(k[i])) s.fail(n, "axis_torque_nm_per_a: values must be finite");
    }
    c.power.axis_torque_nm_per_a = k;
  }
  s.finish();
}

}  // namespace

GatewayConfig parse_gateway_config(const std::string& yaml_text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw InputError(source_name + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  GatewayConfig config;
  config.source_file = source_name;
  Section top(root, "top level", source_name);
  read_rsi(top.child("rsi"), config);
  read_limits(top.child("limits"), config);
  read_camera(top.child("camera"), config);
  read_env(top.child("env"), config);
  read_power(top.child("motor_power"), config);
  top.read("state_every_cycles", config.state_every_cycles);
  if (config.state_every_cycles == 0) top.fail(top.take("state_every_cycles"), "state_every_cycles: must be >= 1");
  top.finish();
  try {
    validate(config.limits);
  } catch (const std::invalid_argument& e) {
    throw InputError(source_name + ": limits: " + e.what());
  }
  if (config.rsi.sen_type.empty() || config.rsi.sen_type.find_first_of("\"<>&") != std::string::npos)
    throw InputError(source_name + ": rsi.sen_type: must be a plain name (it goes into <Sen Type=\"...\">)");
  return config;
}

GatewayConfig load_gateway_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the gateway config");
  std::stringstream text;
  text << in.rdbuf();
  return parse_gateway_config(text.str(), path);
}

}  // namespace vpf::gateway
