#pragma once
// SimWorld state -> vpf topic messages. Pure conversions (translation
// apart from transport), shared by the expert and the env loops.

#include "idl/vpf_topics.h"
#include "pipeline/step_ids.h"
#include "sim_publisher/env/sim_world.h"

namespace vpf::sim {

using ::vpf::kCorrectiveStepBase;  // corrective samples' step ids (pipeline/step_ids.h)

msg::StepKey step_key(uint32_t env_id, uint32_t episode, uint32_t step);
msg::TcpPose tcp_message(const SimWorld& world);
void fill_observation(SimWorld& world, const msg::StepKey& key, msg::Observation& out);
msg::StepResult step_result_message(const SimWorld& world, const msg::StepKey& key, const task::StepOutcome& outcome);
// vpf/path_state: the measured TCP relative to the path, for the observation of `key`.
msg::PathState path_state_message(const SimWorld& world, const msg::StepKey& key);
msg::RobotState robot_state_message(const SimWorld& world, const msg::StepKey& key);
msg::Episode episode_message(const SimWorld& world, uint32_t env_id, uint32_t episode, msg::EpisodeEvent event,
                             msg::EpisodeMode mode, uint64_t seed);
msg::Action expert_action_message(const SimWorld& world, const msg::StepKey& key, bool camera_frame);

}  // namespace vpf::sim
