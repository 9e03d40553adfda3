#include "trainer/learning/sl_config.h"

#include <cstdio>
#include <functional>
#include <map>
#include <sstream>

#include "pipeline/conventions.h"
#include "pipeline/errors.h"
#include "trainer/data/direction_cue.h"

namespace vpf::trainer {
namespace {

std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.15g", v);
  return text;
}

}  // namespace

std::string to_text(const SlConfig& c) {
  std::ostringstream out;
  out << "epochs = " << c.epochs << "\n"
      << "checkpoint_at = " << c.checkpoint_at << "\n"
      << "batch_size = " << c.batch_size << "\n"
      << "test_fraction = " << number(c.test_fraction) << "\n"
      << "brightness = " << number(c.brightness) << "\n"
      << "adam_beta1 = " << number(c.adam_beta1) << "\n"
      << "adam_beta2 = " << number(c.adam_beta2) << "\n"
      << "adam_eps = " << number(c.adam_eps) << "\n"
      << "seed = " << c.seed << "\n"
      << "channels_last = " << (c.channels_last ? 1 : 0) << "\n"
      << "precision = " << c.precision << "\n"
      << "eval_batch_size = " << c.eval_batch_size << "\n"
      << "action_frame = " << c.action_frame << "\n"
      << "realism = " << c.realism << "\n"
      << "direction_cue = " << c.direction_cue << "\n"
      << "cue_jitter_deg = " << number(c.cue_jitter_deg) << "\n"
      << "conventions = " << c.conventions << "\n";
  return out.str();
}

SlConfig sl_config_from_text(const std::string& text, const std::string& where) {
  SlConfig c;
  using Setter = std::function<void(const std::string&)>;
  const auto as_int = [](int64_t& field) { return Setter([&field](const std::string& v) { field = std::stoll(v); }); };
  const auto as_double = [](double& field) { return Setter([&field](const std::string& v) { field = std::stod(v); }); };
  const std::map<std::string, Setter> setters = {
      {"epochs", as_int(c.epochs)},
      {"checkpoint_at", as_int(c.checkpoint_at)},
      {"batch_size", as_int(c.batch_size)},
      {"test_fraction", as_double(c.test_fraction)},
      {"brightness", as_double(c.brightness)},
      {"adam_beta1", as_double(c.adam_beta1)},
      {"adam_beta2", as_double(c.adam_beta2)},
      {"adam_eps", as_double(c.adam_eps)},
      {"seed", [&c](const std::string& v) { c.seed = std::stoull(v); }},
      {"channels_last", [&c](const std::string& v) { c.channels_last = std::stoi(v) != 0; }},
      {"precision", [&c](const std::string& v) { c.precision = v; }},
      {"eval_batch_size", as_int(c.eval_batch_size)},
      {"action_frame", [&c](const std::string& v) { c.action_frame = v; }},
      {"realism", [&c](const std::string& v) { c.realism = v; }},
      {"direction_cue", [&c](const std::string& v) { c.direction_cue = v; }},
      {"cue_jitter_deg", as_double(c.cue_jitter_deg)},
      {"conventions", [&c](const std::string& v) { c.conventions = v; }},
  };
  std::istringstream in(text);
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (line.empty() || line[0] == '#') continue;
    const size_t eq = line.find(" = ");
    const std::string key = eq == std::string::npos ? line : line.substr(0, eq);
    const auto setter = setters.find(key);
    const std::string at = where + ":" + std::to_string(line_no) + ": ";
    if (eq == std::string::npos || setter == setters.end()) throw InputError(at + "unknown config line '" + line + "'");
    try {
      setter->second(line.substr(eq + 3));
    } catch (const std::exception&) {
      throw InputError(at + "bad value in '" + line + "'");
    }
  }
  if (c.precision != "fp32" && c.precision != "bf16")
    throw InputError(where + ": precision must be fp32 or bf16, got '" + c.precision + "'");
  if (c.action_frame != "camera" && c.action_frame != "workbench")
    throw InputError(where + ": action_frame must be camera or workbench, got '" + c.action_frame + "'");
  parse_cue_kind(c.direction_cue, where);
  conventions_from_text(c.conventions, where);  // throws for a malformed one
  if (!(c.cue_jitter_deg >= 0 && c.cue_jitter_deg <= 90))
    throw InputError(where + ": cue_jitter_deg must be in [0, 90], got " + number(c.cue_jitter_deg));
  return c;
}

}  // namespace vpf::trainer
