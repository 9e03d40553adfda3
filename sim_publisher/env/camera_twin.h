#pragma once
// `vpf sim --mode camera --env-id K`: the camera twin. The robot loop without a camera: it
// reads env K's vpf/robot_state (the gateway's, or a sim's), renders the workbench (drawn
// from --path, or a --workbench-image photo) at each reported TCP pose, and publishes
// vpf/camera_frame with that pose and the state's stamp, at most --camera-fps frames a
// second. A gateway with camera.source: dds then makes its observations from them.
// Realism (--realism): the camera's own effects apply (mount offset and jitter, lighting
// drift, sensor noise, motion blur over the exposure along the reported poses); the robot's
// (servo lag, image delay) are the real loop's now, so they are not simulated again.

#include "pipeline/participant.h"
#include "sim_publisher/env/sim_config.h"

namespace vpf::sim {

struct CameraTwinSummary {
  uint64_t robot_states = 0;  // of env K
  uint64_t frames = 0;        // published
  double wall_s = 0;
};

CameraTwinSummary run_camera(const SimConfig& config, Participant& participant);
std::string describe(const CameraTwinSummary& summary);

}  // namespace vpf::sim
