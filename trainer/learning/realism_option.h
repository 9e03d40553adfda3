#pragma once
// `vpf train --realism NAME[:key=value,..]`: the trainer does not simulate, but records
// the realism profile of the cell its data came from (SL) or its envs run (PPO) in the
// checkpoint, so a policy says where it learnt. The text is checked by the simulation's
// own parser (one UsageError naming --realism, the key and its range); "help" prints the
// profile table and exits 0, as `vpf sim --realism help` does.

#include <string>

namespace vpf::trainer {

std::string checked_realism(const std::string& text);

}  // namespace vpf::trainer
