#pragma once
// The conventions a policy depends on beyond its weights: who turns the camera, how much of
// the workbench the image shows, the image size, the time per step, and the robot. An env
// advertises its own on vpf/env_info; a checkpoint records those of the envs it learnt
// from; `vpf eval`, `vpf train ppo`, vpf sim and vpf gateway refuse to pair a policy with
// an env whose conventions differ (the policy would see images it never saw in training).
// Text form, as checkpoints and vpf/env_command carry it:
//   heading=follow;camera_footprint_m=0.096;image_px=64x64;control_step_s=0.032;robot=irb4600

#include <cstdint>
#include <string>

#include "idl/vpf_topics.h"

namespace vpf {

struct Conventions {
  std::string heading;                                    // "fixed", "follow" or "action"; empty: unknown
  double camera_footprint_m = 0;                          // 0: unknown
  std::uint32_t image_width_px = 0, image_height_px = 0;  // 0: unknown
  double control_step_s = 0;                              // 0: unknown, or a step that lasts until the TCP settles
  double max_turn_per_step_rad = 0;                       // 0: unknown
  std::string robot;                                      // empty: unknown
  bool known() const { return !heading.empty() || camera_footprint_m > 0 || image_width_px > 0; }
};

std::string to_text(const Conventions& c);
// Throws InputError naming `where` for a malformed text; unknown keys are an error too.
Conventions conventions_from_text(const std::string& text, const std::string& where);
Conventions conventions_of(const msg::EnvInfo& info);
void fill_env_info(const Conventions& c, msg::EnvInfo& info);

// Empty when a policy trained under `policy` may drive an env with `env`; otherwise one
// sentence naming each convention that differs, both values. Unknown values are not
// compared. The robot is not compared: a policy trained on one robot's images driving
// another robot is the paper's sim-to-real transfer (robot_note says so instead).
std::string convention_mismatch(const Conventions& policy, const Conventions& env);
// "" or a one-line note when the robots differ.
std::string robot_note(const Conventions& policy, const Conventions& env);

}  // namespace vpf
