#pragma once
// The topics every simulated environment writes, in expert and env mode alike.

#include <chrono>
#include <cstdio>

#include <optional>

#include "pipeline/batch_writer.h"
#include "pipeline/stop.h"
#include "pipeline/writer.h"
#include "sim_publisher/env/sim_config.h"

namespace vpf::sim {

// The writers of one simulated environment.
struct SimWriters {
  explicit SimWriters(Participant& p) : observation(p), step_result(p), robot_state(p), episode(p), env_info(p) {}
  Writer<msg::Observation> observation;
  Writer<msg::StepResult> step_result;
  Writer<msg::RobotState> robot_state;
  Writer<msg::Episode> episode;
  Writer<msg::EnvInfo> env_info;
  std::optional<ObservationBatchWriter> observation_batches;  // expert --batch

  void batch_observations(Participant& p) { observation_batches.emplace(p); }
  // On vpf/observation, or into the next batch.
  bool write_observation(const msg::Observation& o) {
    return observation_batches ? observation_batches->write(o) : observation.write(o);
  }
  // A batch goes out before an episode marker, so readers have the episode's images first.
  bool flush_observations() { return !observation_batches || observation_batches->flush(); }

  // vpf/env_info: this env's conventions, and why the last reset was refused ("" if none).
  void publish_env_info(const SimConfig& config, const std::string& refused = "") {
    msg::EnvInfo info;
    info.env_id(config.env_id);
    info.kind("sim");
    fill_env_info(sim_conventions(config), info);
    info.refused(refused);
    env_info.write(info);
  }

  // Before a writer is destroyed, every reliable reader must have every sample.
  void flush(std::chrono::seconds timeout = std::chrono::seconds(10)) {
    const bool batches = !observation_batches || observation_batches->wait_acknowledged(timeout);
    const bool all = batches & observation.wait_acknowledged(timeout) & step_result.wait_acknowledged(timeout) &
                     robot_state.wait_acknowledged(timeout) & episode.wait_acknowledged(timeout) &
                     env_info.wait_acknowledged(timeout);
    if (!all && !stop_requested())
      std::fprintf(stderr, "vpf sim: warning: a reliable reader did not acknowledge every sample within %lld s\n",
                   static_cast<long long>(timeout.count()));
  }
};

}  // namespace vpf::sim
