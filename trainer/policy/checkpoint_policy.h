#pragma once
// A checkpoint as a policy for closed-loop evaluation (vpf eval): the actor of Table I
// with its weights, run in inference mode (no exploration noise, no gradients), and its
// Eq. 1-2 output scaling, so the function returns the TCP step in metres. The action
// frame it learnt comes from the checkpoint's config (checkpoint_frame.h); the caller
// must run the sim with that frame. Torch-free header: only checkpoint_policy.cc
// includes libtorch (measurements on this machine: one such TU costs ~20 s to compile).

#include <cstdint>
#include <functional>
#include <string>

#include <Eigen/Core>

namespace vpf::policy {

struct CheckpointPolicy {
  std::string file;
  std::string action_frame;   // "camera" or "workbench", as learnt
  std::string realism;        // the --realism it learnt in (checkpoint_frame.h: realism_of)
  int64_t epoch = 0;          // epochs done when it was written
  bool has_critic = false;    // written by PPO (actor + critic) rather than SL
  std::string scaling_text;   // OutputScaling::describe(), for the start banner
  std::string direction_cue;  // "none" or "previous-step" (data/direction_cue.h)
  std::string conventions;    // of the envs it learnt from (pipeline/conventions.h text); "": unknown
  // 64 x 64 x 3 RGB bytes (row 0 at the top) and the step it took last (metres, zero at an
  // episode's first step; read only by an actor with a direction cue) -> (dx, dy) in metres.
  // Not thread-safe.
  std::function<Eigen::Vector2d(const uint8_t* rgb, const Eigen::Vector2d& previous_step_m)> act;
};

// Throws InputError naming the file for a missing, corrupt or foreign checkpoint, one
// without a fitted scaling, or one whose config names no valid action frame.
// `threads`: libtorch CPU threads for inference.
CheckpointPolicy load_checkpoint_policy(const std::string& file, int threads);

}  // namespace vpf::policy
