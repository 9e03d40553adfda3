#pragma once
// One checkpoint file holds a whole training state: actor (+ critic when present)
// weights, their Adam states, the Eq. 1-2 scaling, the effective config (text), the
// epoch and the seed. Layout:
//   "VPFCKPT\n"  u32 format version  u64 payload bytes  u64 FNV-1a-64 of the payload
//   payload: a torch::serialize archive (zip) with keys network, epoch, seed, config,
//            scaling, actor, actor_optimizer [, critic, critic_optimizer]
// The length and checksum catch truncated or corrupted files before torch sees them;
// "network" (every parameter's name and shape) catches a checkpoint of another network,
// which torch would otherwise load by silently resizing tensors.
// Every failure to load is an InputError naming the file. Files are written to
// FILE.tmp and renamed, so a crash never leaves half a checkpoint under FILE.

#include <cstdint>
#include <string>

#include <torch/optim/optimizer.h>

#include "trainer/learning/output_scaling.h"
#include "trainer/nets/actor_net.h"
#include "trainer/nets/critic_net.h"

namespace vpf::trainer {

constexpr uint32_t kCheckpointVersion = 1;

struct CheckpointInfo {
  int64_t epoch = 0;  // epochs done: training resumes at this 0-based epoch
  uint64_t seed = 0;
  std::string config_text;  // the effective config of the run that wrote it
  OutputScaling scaling;
  bool has_critic = false;
};

void save_checkpoint(const std::string& file, const CheckpointInfo& info, Actor& actor,
                     torch::optim::Optimizer& actor_optimizer, Critic* critic = nullptr,
                     torch::optim::Optimizer* critic_optimizer = nullptr);

// Checks the file and reads everything but the weights.
CheckpointInfo read_checkpoint_info(const std::string& file);

// Loads weights (and optimiser states where given) into the caller's modules.
CheckpointInfo load_checkpoint(const std::string& file, Actor& actor, torch::optim::Optimizer* actor_optimizer,
                               Critic* critic = nullptr, torch::optim::Optimizer* critic_optimizer = nullptr);

}  // namespace vpf::trainer
