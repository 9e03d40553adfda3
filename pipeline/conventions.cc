#include "pipeline/conventions.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "pipeline/errors.h"

namespace vpf {
namespace {

constexpr double kFootprintTolerance = 0.02;    // 2 %: the same camera, measured twice
constexpr double kControlStepTolerance = 1e-6;  // s
constexpr double kTurnTolerance_rad = 1e-3;

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

double parse_number(const std::string& key, const std::string& value, const std::string& where) {
  try {
    size_t used = 0;
    const double v = std::stod(value, &used);
    if (used == value.size() && std::isfinite(v) && v >= 0) return v;
  } catch (const std::exception&) {
  }
  throw InputError(where + ": conventions: " + key + " must be a number >= 0, got '" + value + "'");
}

void add_difference(std::string& out, const std::string& what, const std::string& policy, const std::string& env) {
  out += (out.empty() ? "" : "; ") + what + " " + policy + " (policy) vs " + env + " (env)";
}

}  // namespace

std::string to_text(const Conventions& c) {
  std::string t = "heading=" + c.heading;
  t += ";camera_footprint_m=" + number(c.camera_footprint_m);
  t += ";image_px=" + std::to_string(c.image_width_px) + "x" + std::to_string(c.image_height_px);
  t += ";control_step_s=" + number(c.control_step_s);
  t += ";max_turn_per_step_rad=" + number(c.max_turn_per_step_rad);
  t += ";robot=" + c.robot;
  return t;
}

Conventions conventions_from_text(const std::string& text, const std::string& where) {
  Conventions c;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ';')) {
    if (item.empty()) continue;
    const size_t eq = item.find('=');
    if (eq == std::string::npos) throw InputError(where + ": conventions: '" + item + "' is not key=value");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    if (key == "heading") {
      if (!value.empty() && value != "fixed" && value != "follow" && value != "action")
        throw InputError(where + ": conventions: heading must be fixed, follow or action, got '" + value + "'");
      c.heading = value;
    } else if (key == "camera_footprint_m") {
      c.camera_footprint_m = parse_number(key, value, where);
    } else if (key == "image_px") {
      unsigned w = 0, h = 0;
      char x = 0, extra = 0;
      if (std::sscanf(value.c_str(), "%u%c%u%c", &w, &x, &h, &extra) != 3 || x != 'x')
        throw InputError(where + ": conventions: image_px must be WIDTHxHEIGHT, got '" + value + "'");
      c.image_width_px = w;
      c.image_height_px = h;
    } else if (key == "control_step_s") {
      c.control_step_s = parse_number(key, value, where);
    } else if (key == "max_turn_per_step_rad") {
      c.max_turn_per_step_rad = parse_number(key, value, where);
    } else if (key == "robot") {
      c.robot = value;
    } else {
      throw InputError(where + ": conventions: unknown key '" + key + "'");
    }
  }
  return c;
}

Conventions conventions_of(const msg::EnvInfo& info) {
  Conventions c;
  c.heading = info.heading();
  c.camera_footprint_m = info.camera_footprint_m();
  c.image_width_px = info.image_width_px();
  c.image_height_px = info.image_height_px();
  c.control_step_s = info.control_step_s();
  c.max_turn_per_step_rad = info.max_turn_per_step_rad();
  c.robot = info.robot();
  return c;
}

void fill_env_info(const Conventions& c, msg::EnvInfo& info) {
  info.heading(c.heading);
  info.camera_footprint_m(c.camera_footprint_m);
  info.image_width_px(c.image_width_px);
  info.image_height_px(c.image_height_px);
  info.control_step_s(c.control_step_s);
  info.max_turn_per_step_rad(c.max_turn_per_step_rad);
  info.robot(c.robot);
}

std::string convention_mismatch(const Conventions& p, const Conventions& e) {
  std::string out;
  if (!p.heading.empty() && !e.heading.empty() && p.heading != e.heading)
    add_difference(out, "heading", p.heading, e.heading);
  if (p.camera_footprint_m > 0 && e.camera_footprint_m > 0 &&
      std::fabs(p.camera_footprint_m - e.camera_footprint_m) > kFootprintTolerance * p.camera_footprint_m)
    add_difference(out, "camera footprint", number(p.camera_footprint_m * 1e3) + " mm",
                   number(e.camera_footprint_m * 1e3) + " mm");
  if (p.image_width_px > 0 && e.image_width_px > 0 &&
      (p.image_width_px != e.image_width_px || p.image_height_px != e.image_height_px))
    add_difference(out, "image size", std::to_string(p.image_width_px) + "x" + std::to_string(p.image_height_px),
                   std::to_string(e.image_width_px) + "x" + std::to_string(e.image_height_px));
  // A gateway's step lasts until the TCP settles (0): only two fixed steps can differ.
  if (p.control_step_s > 0 && e.control_step_s > 0 &&
      std::fabs(p.control_step_s - e.control_step_s) > kControlStepTolerance)
    add_difference(out, "control step", number(p.control_step_s * 1e3) + " ms", number(e.control_step_s * 1e3) + " ms");
  // The largest turn per step shapes what a follow / action policy sees after a bend.
  if (p.heading != "fixed" && p.max_turn_per_step_rad > 0 && e.max_turn_per_step_rad > 0 &&
      std::fabs(p.max_turn_per_step_rad - e.max_turn_per_step_rad) > kTurnTolerance_rad)
    add_difference(out, "largest turn per step", number(p.max_turn_per_step_rad * 180 / M_PI) + " deg",
                   number(e.max_turn_per_step_rad * 180 / M_PI) + " deg");
  return out;
}

std::string robot_note(const Conventions& p, const Conventions& e) {
  if (p.robot.empty() || e.robot.empty() || p.robot == e.robot) return "";
  return "the policy learnt on " + p.robot + " and drives " + e.robot + " (sim-to-real, as in the paper)";
}

}  // namespace vpf
