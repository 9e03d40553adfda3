#include "trainer/policy/own_sim_env.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "pipeline/errors.h"
#include "pipeline/stop.h"

namespace vpf::policy {
namespace {

namespace fs = std::filesystem;

// Env ids 0x7E000000 + pid: far above the ids people give their sims (0, 1, ...).
constexpr std::uint32_t kOwnEnvIdBase = 0x7E000000u;

}  // namespace

OwnSimEnv::OwnSimEnv(const std::vector<std::string>& sim_args)
    : env_id_(kOwnEnvIdBase + (static_cast<std::uint32_t>(getpid()) & 0xFFFFFFu)) {
  log_dir_ = (fs::temp_directory_path() / ("vpf-eval-" + std::to_string(getpid()))).string();
  std::error_code error;
  fs::create_directories(log_dir_, error);
  if (error) throw InputError("vpf eval: cannot create the folder for its simulation's log '" + log_dir_ + "'");
  children_ = std::make_unique<ChildProcesses>(own_bin_dir(), log_dir_);
  std::vector<std::string> args = {"--mode", "env", "--env-id", std::to_string(env_id_)};
  args.insert(args.end(), sim_args.begin(), sim_args.end());
  sim_ = children_->start("sim", "vpf-sim", args);
}

void OwnSimEnv::wait_ready(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (last_line_of(children_->log_file(sim_), "ready, waiting").empty()) {
    check_running();
    if (stop_requested()) throw InputError("stopped by a signal while vpf eval's simulation started");
    if (std::chrono::steady_clock::now() > deadline)
      throw InputError("vpf eval: its simulation (vpf sim --mode env) did not start within " +
                       std::to_string(static_cast<int>(timeout_s)) + " s; its log: " + children_->log_file(sim_));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

OwnSimEnv::~OwnSimEnv() {
  children_->stop_all(2.0);
  if (!keep_log_) {
    std::error_code error;
    fs::remove_all(log_dir_, error);
  }
}

std::string OwnSimEnv::last_error() const {
  std::string line = last_line_of(children_->log_file(sim_), "error");
  if (line.empty()) line = last_line_of(children_->log_file(sim_));
  return line;
}

void OwnSimEnv::check_running() {
  if (children_->running(sim_)) return;
  throw InputError("vpf eval: its simulation (vpf sim --mode env) exited with code " +
                   std::to_string(children_->exit_code(sim_)) + ": " + last_error());
}

void OwnSimEnv::finish() {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (children_->running(sim_) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const int code = children_->running(sim_) ? children_->stop(sim_, 2.0) : children_->exit_code(sim_);
  keep_log_ = code != 0;
  if (keep_log_)
    std::fprintf(stderr, "vpf eval: warning: its simulation exited with code %d; its log: %s\n", code,
                 children_->log_file(sim_).c_str());
}

}  // namespace vpf::policy
