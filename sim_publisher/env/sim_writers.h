#pragma once
// The topics every simulated environment writes, in expert and env mode alike.

#include <chrono>
#include <cstdio>

#include "pipeline/stop.h"
#include "pipeline/writer.h"

namespace vpf::sim {

// The writers of one simulated environment.
struct SimWriters {
  explicit SimWriters(Participant& p) : observation(p), step_result(p), robot_state(p), episode(p) {}
  Writer<msg::Observation> observation;
  Writer<msg::StepResult> step_result;
  Writer<msg::RobotState> robot_state;
  Writer<msg::Episode> episode;

  // Before a writer is destroyed, every reliable reader must have every sample.
  void flush(std::chrono::seconds timeout = std::chrono::seconds(10)) const {
    const bool all = observation.wait_acknowledged(timeout) & step_result.wait_acknowledged(timeout) &
                     robot_state.wait_acknowledged(timeout) & episode.wait_acknowledged(timeout);
    if (!all && !stop_requested())
      std::fprintf(stderr, "vpf sim: warning: a reliable reader did not acknowledge every sample within %lld s\n",
                   static_cast<long long>(timeout.count()));
  }
};

}  // namespace vpf::sim
