#pragma once
// `vpf eval --expert`: the simulation's expert rule (SimWorld::expert_step) as an oracle that
// drives any env: it knows the path in travel order and steps from where its own steps so
// far lead (the first observation's TCP, then + each step) to the next waypoint, in the
// workbench frame. It reads only the observations' TCP pose and step, so it needs no
// simulation code, and against the gateway it checks the real loop (~0 mm when all is well).

#include <Eigen/Core>

#include "idl/vpf_topics.h"
#include "task/path/path.h"
#include "task/path_spec.h"

namespace vpf::policy {

class PathExpert {
 public:
  explicit PathExpert(task::Path travel_order);
  // The step for observation `obs` (its key's step k aims at waypoint k + 1, the last one
  // once passed).
  Eigen::Vector2d operator()(const msg::Observation& obs, const Eigen::Vector2d& previous_step_m);

 private:
  task::Path path_;
  Eigen::Vector2d goal_m_ = Eigen::Vector2d::Zero();
};

// The expert for a run: the path of `spec` as that run's env loads it (resolved for the
// run's seed, e.g. "generated"), with `options` (the env's resampling and smoothing).
PathExpert path_expert_for(const std::string& spec, const task::PathOptions& options, int direction, uint64_t seed);

}  // namespace vpf::policy
