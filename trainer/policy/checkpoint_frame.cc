#include "trainer/policy/checkpoint_frame.h"

#include <sstream>

#include "pipeline/errors.h"

namespace vpf::policy {

std::string action_frame_of(const std::string& config_text, const std::string& file) {
  std::istringstream in(config_text);
  std::string found;
  for (std::string line; std::getline(in, line);) {
    const std::string key = "action_frame";
    if (line.rfind(key, 0) != 0) continue;
    const size_t eq = line.find('=', key.size());
    if (eq == std::string::npos || line.find_first_not_of(' ', key.size()) != eq) continue;
    const size_t start = line.find_first_not_of(' ', eq + 1);
    const size_t end = line.find_last_not_of(" \r");
    found = start == std::string::npos ? "" : line.substr(start, end - start + 1);
  }
  if (found.empty())
    throw InputError("checkpoint '" + file + "': its config names no action_frame (camera or workbench)");
  if (found != "camera" && found != "workbench")
    throw InputError("checkpoint '" + file + "': action_frame must be camera or workbench, got '" + found + "'");
  return found;
}

namespace {
// The value of the last "KEY = VALUE" line whose text starts with `prefix` + KEY; "" if none.
std::string last_value(const std::string& config_text, const std::string& prefixed_key) {
  std::istringstream in(config_text);
  std::string found;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefixed_key + " = ", 0) != 0) continue;
    const size_t start = prefixed_key.size() + 3, end = line.find_last_not_of(" \r");
    found = end == std::string::npos || end < start ? "" : line.substr(start, end - start + 1);
  }
  return found;
}
}  // namespace

std::string realism_of(const std::string& config_text) {
  const std::string ppo = last_value(config_text, "# ppo.realism");
  if (!ppo.empty()) return ppo;
  const std::string sl = last_value(config_text, "realism");
  return sl.empty() ? "ideal" : sl;
}

void check_action_frame(const std::string& frame, bool camera_frame_actions, const std::string& file) {
  const std::string sim_frame = camera_frame_actions ? "camera" : "workbench";
  if (frame == sim_frame) return;
  throw InputError("checkpoint '" + file + "' learnt " + frame +
                   "-frame actions, but the sim would apply them in the " + sim_frame +
                   " frame; run it with --action-frame " + frame);
}

}  // namespace vpf::policy
