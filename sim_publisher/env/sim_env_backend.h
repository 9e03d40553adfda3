#pragma once
// The Bullet world as an env_server backend: `vpf sim --mode env`. Every call answers at
// once (a step is one control period of simulated time).

#include "env_server/env_backend.h"
#include "pipeline/writer.h"
#include "sim_publisher/env/sim_node.h"
#include "sim_publisher/env/sim_world.h"

namespace vpf::sim {

class SimEnvBackend : public env::EnvBackend {
 public:
  SimEnvBackend(const SimConfig& config, Participant& participant);

  const char* kind() const override { return "sim"; }
  std::string log_prefix() const override;
  Conventions conventions() const override { return sim_conventions(config_); }
  std::string conventions_owner() const override { return "this sim"; }
  env::EpisodeStart begin(const env::EpisodeRequest& request) override;
  env::Readiness observe(const msg::StepKey& key, msg::Observation& out,
                         std::optional<msg::PathState>& path_state) override;
  void start_step(const msg::Action& action) override;
  std::optional<env::StepReport> finish_step() override;
  void end(msg::EndReason reason) override;
  env::EpisodeMeasures measures() const override;

  // Episodes, steps, distances and energy so far (stale/invalid actions are the server's).
  const RunSummary& summary() const { return summary_; }
  bool flush(std::chrono::milliseconds timeout) const { return robot_states_.wait_acknowledged(timeout); }

 private:
  SimConfig config_;
  SimWorld world_;
  Writer<msg::RobotState> robot_states_;
  std::string current_path_;
  std::optional<env::StepReport> step_;  // the step start_step() made, until finish_step() reports it
  RunSummary summary_;
};

}  // namespace vpf::sim
