#pragma once
// Which action frame a checkpoint learnt, and whether a sim config runs it that way.
// A policy trained on camera-frame steps (x image right, y image up) moves nonsense in
// workbench metres and vice versa, so vpf eval refuses a mismatch instead of measuring it.
// Reads only the "action_frame = camera|workbench" line of the checkpoint's config text,
// so it works for any trainer's config (SL, PPO) that records the frame. Torch-free.

#include <string>

namespace vpf::policy {

// "camera" or "workbench". Throws InputError naming `file` when the config has no
// action_frame line or an unknown value.
std::string action_frame_of(const std::string& config_text, const std::string& file);

// The --realism a checkpoint learnt in: its PPO envs' ("# ppo.realism = ..."), else its SL
// data's ("realism = ..."), else "ideal" (checkpoints from before realism profiles).
std::string realism_of(const std::string& config_text);

// Throws InputError naming the file and the flag to give when `frame` is not the frame
// the sim applies actions in (camera_frame_actions).
void check_action_frame(const std::string& frame, bool camera_frame_actions, const std::string& file);

}  // namespace vpf::policy
