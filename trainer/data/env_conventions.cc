#include "trainer/data/env_conventions.h"

#include "pipeline/conventions.h"
#include "pipeline/errors.h"

namespace vpf::trainer {

std::string check_env_conventions(EnvDriver& driver, size_t env_index, const std::string& policy_conventions,
                                  const std::string& checkpoint, std::chrono::milliseconds timeout) {
  const std::string env_text =
      "env " + std::to_string(driver.env_ids().at(env_index)) + " on DDS domain " + std::to_string(driver.domain_id());
  const std::optional<msg::EnvInfo> info = driver.env_info(env_index, timeout);
  if (!info) return env_text + " publishes no vpf/env_info (an older vpf?): conventions not checked";
  if (policy_conventions.empty())
    return "checkpoint '" + checkpoint +
           "' records no conventions (trained from data without vpf/env_info): not checked";
  const Conventions policy = conventions_from_text(policy_conventions, "checkpoint '" + checkpoint + "'");
  const Conventions env = conventions_of(*info);
  const std::string mismatch = convention_mismatch(policy, env);
  if (!mismatch.empty())
    throw InputError("checkpoint '" + checkpoint + "' was trained under other conventions than " + env_text + " (" +
                     info->kind() + "): " + mismatch);
  return robot_note(policy, env);
}

}  // namespace vpf::trainer
