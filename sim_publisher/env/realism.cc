#include "sim_publisher/env/realism.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <stdexcept>

#include "pipeline/errors.h"

namespace vpf::sim {
namespace {

const char* kOption = "option '--realism'";
const char* kMotionKey = "motion";  // the one key that takes a word

gateway::MotionMode parse_motion(const std::string& text) {
  try {
    return gateway::parse_motion_mode(text);
  } catch (const std::invalid_argument&) {
    throw UsageError(std::string(kOption) + ": key 'motion' must be settle or stream, got '" + text + "'");
  }
}

std::string motion_text(const RealismProfile& profile) {
  return std::string(gateway::motion_mode_name(profile.motion));
}

std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

std::string range_text(const RealismParameter& p) {
  return std::string(p.integer ? "an integer in [" : "[") + number_text(p.min) + ", " + number_text(p.max) + "] " +
         p.unit;
}

std::string profile_names() {
  std::string names;
  for (const auto& preset : realism_presets()) names += (names.empty() ? "" : ", ") + preset.profile.name;
  return names;
}

const RealismPreset& preset_named(const std::string& name) {
  for (const auto& preset : realism_presets())
    if (preset.profile.name == name) return preset;
  throw UsageError(std::string(kOption) + ": unknown profile '" + name + "'; profiles: " + profile_names() +
                   " ('--realism help' lists their parameters)");
}

const RealismParameter& parameter_named(const std::string& key) {
  for (const auto& p : realism_parameters())
    if (key == p.key) return p;
  std::string keys = kMotionKey;
  for (const auto& p : realism_parameters()) keys += std::string(", ") + p.key;
  throw UsageError(std::string(kOption) + ": unknown key '" + key + "'; keys: " + keys);
}

double parse_value(const RealismParameter& p, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  const bool numeric = !text.empty() && *end == '\0' && errno == 0 && std::isfinite(value);
  const bool in_range = numeric && value >= p.min && value <= p.max && (!p.integer || value == std::floor(value));
  if (!in_range)
    throw UsageError(std::string(kOption) + ": key '" + p.key + "' must be " + range_text(p) + ", got '" + text + "'");
  return value;
}

void apply_override(RealismProfile& profile, const std::string& item, std::set<std::string>& seen) {
  const size_t eq = item.find('=');
  if (eq == std::string::npos)
    throw UsageError(std::string(kOption) + ": expected KEY=VALUE after the profile name, got '" + item + "'");
  const std::string key = item.substr(0, eq);
  if (key == kMotionKey) {
    if (!seen.insert(key).second) throw UsageError(std::string(kOption) + ": key '" + key + "' given twice");
    profile.motion = parse_motion(item.substr(eq + 1));
    return;
  }
  const RealismParameter& p = parameter_named(key);
  if (!seen.insert(key).second) throw UsageError(std::string(kOption) + ": key '" + key + "' given twice");
  profile.*p.field = parse_value(p, item.substr(eq + 1));
}

std::string source_of(const RealismPreset& preset, const char* key) {
  for (const auto& s : preset.sources)
    if (std::string(s.key) == key || std::string(s.key) == "*") return s.source;
  return "";
}

}  // namespace

bool RealismProfile::is_ideal() const {
  return motion == gateway::MotionMode::kSettle && max_speed_m_s == 0 && max_accel_m_s2 == 0 && max_turn_deg_s == 0 &&
         max_turn_accel_deg_s2 == 0 && servo_tau_s == 0 && correction_delay_cycles == 0 && delay_s == 0 &&
         delay_jitter_s == 0 && frame_drop_p == 0 && frame_repeat_p == 0 && camera_scale_error == 0 &&
         exposure_s == 0 && mount_x_m == 0 && mount_y_m == 0 && mount_yaw_rad == 0 && mount_jitter_m == 0 &&
         mount_jitter_rad == 0 && light_drift == 0 && light_jitter == 0;
}

RealismProfile parse_realism(const std::string& text) {
  const size_t colon = text.find(':');
  RealismProfile profile = preset_named(text.substr(0, colon)).profile;
  if (colon == std::string::npos) return profile;
  const std::string overrides = text.substr(colon + 1);
  if (overrides.empty()) throw UsageError(std::string(kOption) + ": expected KEY=VALUE,... after '" + text + "'");
  std::set<std::string> seen;
  size_t start = 0;
  while (start <= overrides.size()) {
    const size_t comma = std::min(overrides.find(',', start), overrides.size());
    apply_override(profile, overrides.substr(start, comma - start), seen);
    start = comma + 1;
  }
  return profile;
}

int dead_time_steps(const RealismProfile& p, double control_step_s) {
  if (p.is_ideal() || p.motion == gateway::MotionMode::kSettle) return 0;
  const double dead_s = p.delay_s + p.correction_delay_cycles * p.rsi_cycle_s + p.servo_tau_s;
  return static_cast<int>(std::ceil(dead_s / control_step_s - 1e-9));
}

double corrective_gain_for(const RealismProfile& p, double control_step_s) {
  const int d = dead_time_steps(p, control_step_s);
  if (d == 0) return 1.0;
  return 0.5 * 2 * std::sin(M_PI / (2.0 * (2 * d + 1)));
}

RealismProfile randomised_cell(const RealismProfile& profile, double spread, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  RealismProfile cell = profile;
  for (double RealismProfile::*field :
       {&RealismProfile::servo_tau_s, &RealismProfile::delay_s, &RealismProfile::max_accel_m_s2}) {
    const double factor = 1 + spread * unit(rng);
    for (const RealismParameter& p : realism_parameters())
      if (p.field == field) cell.*field = std::clamp(profile.*field * factor, p.min, p.max);
  }
  return cell;
}

std::string realism_help_text() {
  std::string out =
      "--realism NAME[:KEY=VALUE,...]: how far the simulated cell departs from an ideal one.\n"
      "A profile sets servo dynamics, image delay, exposure, camera mount, noise and lighting only;\n"
      "the kinematic robot model stays --robot's (the KR6 reaches only 1.0 x 0.44 m of the bench).\n\n"
      "parameters (key, range, meaning):\n";
  char line[512];
  std::snprintf(line, sizeof line, "  %-23s %-29s %s\n", kMotionKey, "settle | stream",
                "settle: each step waits until the arm has arrived, the image shows it at rest (vpf gateway's "
                "default); stream: an action every control step, the image taken while moving");
  out += line;
  for (const auto& p : realism_parameters()) {
    std::snprintf(line, sizeof line, "  %-23s %-29s %s\n", p.key, range_text(p).c_str(), p.meaning);
    out += line;
  }
  for (const auto& preset : realism_presets()) {
    out += "\nprofile " + preset.profile.name + ": " + preset.summary + "\n";
    const bool one_source = preset.sources.size() == 1 && std::string(preset.sources[0].key) == "*";
    if (one_source) out += std::string("  source of every value: ") + preset.sources[0].source + "\n";
    std::snprintf(line, sizeof line, "  %-23s = %-14s %s", kMotionKey, motion_text(preset.profile).c_str(),
                  one_source ? "" : source_of(preset, kMotionKey).c_str());
    std::string motion_line = line;
    motion_line.erase(motion_line.find_last_not_of(' ') + 1);
    out += motion_line + "\n";
    for (const auto& p : realism_parameters()) {
      const std::string value = number_text(preset.profile.*p.field) + " " + p.unit;
      std::snprintf(line, sizeof line, "  %-23s = %-14s %s", p.key, value.c_str(),
                    one_source ? "" : source_of(preset, p.key).c_str());
      std::string text = line;
      text.erase(text.find_last_not_of(' ') + 1);
      out += text + "\n";
    }
  }
  return out;
}

std::string describe(const RealismProfile& profile) {
  if (profile.is_ideal()) return "realism " + profile.name + " (exact servo, image at rest, no delay, exact mount)";
  std::string out = "realism " + profile.name + ": motion=" + motion_text(profile);
  for (const auto& p : realism_parameters()) out += std::string(" ") + p.key + "=" + number_text(profile.*p.field);
  return out;
}

}  // namespace vpf::sim
