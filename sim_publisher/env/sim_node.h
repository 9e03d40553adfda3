#pragma once
// The simulation on DDS. Topics (docs/reference.md, Topics):
//   writes vpf/observation, vpf/step_result, vpf/robot_state, vpf/episode, and in
//          expert mode vpf/action (the expert's label, source EXPERT)
//   reads  vpf/env_command, and in env mode vpf/action (the policy's step)
//
// Expert mode: per waypoint, an Observation and the expert Action with the same key,
// then the step is applied and its StepResult and RobotState follow.
// Env mode (lock step): on a reset, Episode BEGIN and Observation(step 0); for each
// Action matching (env, episode, step): apply, StepResult, RobotState, and either the
// next Observation or Episode END (then it waits for the next reset).

#include "pipeline/participant.h"
#include "sim_publisher/env/sim_config.h"
#include "task/episode_tracker.h"

namespace vpf::sim {

struct RunSummary {
  uint32_t episodes = 0;
  uint64_t steps = 0;
  uint32_t completed = 0;
  double mean_distance_m = 0;  // over every step of every episode
  double energy_j = 0;
  double wall_s = 0;
  uint64_t stale_actions = 0;    // env mode: actions for a step that was not current
  uint64_t invalid_actions = 0;  // env mode: actions with NaN / infinite values, ignored
  uint64_t rejected_resets = 0;  // env mode: resets naming a path that could not be loaded
  void add_episode(const task::EpisodeTracker& episode);
};

RunSummary run_expert(const SimConfig& config, Participant& participant);
RunSummary run_env(const SimConfig& config, Participant& participant);
std::string describe(const RunSummary& summary);

}  // namespace vpf::sim
