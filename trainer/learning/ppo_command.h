#pragma once
// `vpf train ppo`: PPO (paper §5) from an SL actor, driving running `vpf sim --mode env`
// processes over DDS. Torch-free header.

namespace vpf::trainer {

// argv[0] is "ppo". Returns the exit code; throws UsageError / InputError.
int run_ppo_command(int argc, const char* const* argv);

}  // namespace vpf::trainer
