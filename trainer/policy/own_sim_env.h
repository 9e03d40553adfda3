#pragma once
// vpf eval's own simulation: without --drive-env, eval starts `vpf sim --mode env` as a
// child on its own DDS domain settings with the world options it was given, and drives it
// over DDS like any other env, so evaluation, like training, runs on DDS and the trainer
// links no simulation code. The child takes a private env id (from this process's id), so
// evaluations beside each other, or beside a training run's envs, never mix. Its log is a
// file in a temporary folder, removed when all went well.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/child_processes.h"

namespace vpf::policy {

class OwnSimEnv {
 public:
  // Starts the child (it builds its world while eval loads the checkpoint).
  explicit OwnSimEnv(const std::vector<std::string>& sim_args);
  ~OwnSimEnv();
  // Waits until the child says it is ready (up to timeout_s). Throws InputError with the
  // child's own error line when it exits first (a bad sim option, an unreadable URDF), or
  // naming its log when it stays silent.
  void wait_ready(double timeout_s);

  std::uint32_t env_id() const { return env_id_; }
  // Throws InputError with the child's last error line when it has exited.
  void check_running();
  // After COMMAND_CLOSE: waits for a clean exit (else stops it) and removes the log.
  void finish();

 private:
  std::string last_error() const;
  std::uint32_t env_id_;
  std::string log_dir_;
  std::unique_ptr<ChildProcesses> children_;
  ChildProcesses::Handle sim_ = -1;
  bool keep_log_ = true;
};

}  // namespace vpf::policy
