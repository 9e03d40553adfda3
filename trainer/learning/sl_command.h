#pragma once
// `vpf train sl`: collect expert pairs from DDS, then train the actor (paper §4),
// writing the loss CSV and checkpoints to --out. Torch-free header.

namespace vpf::trainer {

// argv[0] is "sl". Returns the exit code; throws UsageError / InputError like every
// vpf command body (pipeline/command_main.h turns them into one line and 2 / 1).
int run_sl_command(int argc, const char* const* argv);

}  // namespace vpf::trainer
