#pragma once
// Before a policy drives an env over DDS (vpf eval --drive-env, vpf train ppo): the env's
// vpf/env_info against the conventions the checkpoint recorded (pipeline/conventions.h).
// A difference is an InputError naming the checkpoint, the env and every convention that
// differs; the env refuses such a reset too (the conventions travel with it).

#include <chrono>
#include <string>

#include "trainer/data/env_driver.h"

namespace vpf::trainer {

// Returns a note for the banner ("" when none): a robot other than the policy's (said, not
// refused: sim-to-real), or an env that publishes no vpf/env_info (nothing checked).
std::string check_env_conventions(EnvDriver& driver, size_t env_index, const std::string& policy_conventions,
                                  const std::string& checkpoint, std::chrono::milliseconds timeout);

}  // namespace vpf::trainer
