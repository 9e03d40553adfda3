// vpf farm: a sim farm on this host, N `vpf sim --mode env` processes with the env ids
// K, K+1, ... for `vpf train ppo --env-ids K,K+1,...` (on this host or another), one
// command to start, watch and stop them. Each env logs to its own file. An env that exits
// on its own with an error is reported (its last error line) and, with --restart, started
// again under the same id: the trainer takes a returning env back. An env closed by its
// trainer (--close-env) ends normally; the farm ends when every env has, or on Ctrl-C.
// Exit code 1 when an env failed and was not restarted.
#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "pipeline/child_processes.h"
#include "pipeline/cli_args.h"
#include "pipeline/command_main.h"
#include "pipeline/dds_options.h"
#include "pipeline/errors.h"
#include "pipeline/stop.h"
#include "sim_publisher/env/sim_cli.h"

namespace vpf::sim {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Options of the farm itself; every other option given goes to each `vpf sim`. --quiet
// quietens the farm: the envs always log in full, to their files, where nobody is bothered
// and the farm reads their "ready" line.
constexpr const char* kFarmOptions[] = {"envs", "first-env-id", "restart", "log-dir", "quiet"};

struct FarmOptions {
  int envs = 1;
  uint32_t first_env_id = 0;
  bool restart = false, quiet = false;
  std::string log_dir;
  std::vector<std::string> sim_args;  // shared by every env
};

bool is_farm_option(const std::string& name) {
  for (const char* own : kFarmOptions)
    if (name == own) return true;
  return false;
}

FarmOptions farm_options_from(const CliArgs& a) {
  for (const char* refused : {"mode", "env-id", "episodes", "wait-subscribers", "render-to"})
    if (a.has(refused))
      throw UsageError(std::string("option '--") + refused + "' is not for a farm: each env is `vpf sim --mode env " +
                       "--env-id K` (give --envs N and --first-env-id K)");
  sim_config_from(a);  // every sim option checked here, once, not N times in N logs
  FarmOptions f;
  const int64_t envs = a.get_int("envs");
  if (envs < 1 || envs > 256) throw UsageError("option '--envs' must be in [1, 256], got '" + a.get("envs") + "'");
  f.envs = static_cast<int>(envs);
  const int64_t first = a.get_int("first-env-id");
  if (first < 0 || first + envs - 1 > 4294967294LL)
    throw UsageError("option '--first-env-id' must leave the env ids in [0, 4294967294], got '" +
                     a.get("first-env-id") + "'");
  f.first_env_id = static_cast<uint32_t>(first);
  f.restart = a.get_switch("restart");
  f.quiet = a.get_switch("quiet");
  f.log_dir = a.has("log-dir") ? a.get("log-dir")
                               : (fs::temp_directory_path() / ("vpf-farm-" + std::to_string(getpid()))).string();
  for (const std::string& name : a.given_names()) {
    if (is_farm_option(name)) continue;
    f.sim_args.push_back("--" + name);
    if (!a.is_switch(name)) f.sim_args.push_back(a.get(name));
  }
  return f;
}

struct FarmEnv {
  uint32_t env_id = 0;
  ChildProcesses::Handle handle = -1;
  bool ended = false, reported_ready = false;
  int restarts = 0;
  Clock::time_point started;
};

class Farm {
 public:
  explicit Farm(const FarmOptions& options) : options_(options), children_(own_bin_dir(), options.log_dir) {
    for (int i = 0; i < options.envs; ++i) {
      FarmEnv env;
      env.env_id = options.first_env_id + static_cast<uint32_t>(i);
      envs_.push_back(env);
      start(envs_.back());
    }
  }

  // Until every env has ended or a stop signal; the exit code.
  int watch() {
    bool all_ready_said = false;
    while (!stop_requested()) {
      size_t ended = 0, ready = 0;
      for (FarmEnv& env : envs_) {
        if (!env.ended && !children_.running(env.handle)) on_exit(env);
        ended += env.ended;
        if (!env.ended && !env.reported_ready &&
            !last_line_of(children_.log_file(env.handle), "ready, waiting").empty())
          env.reported_ready = true;
        ready += env.reported_ready && !env.ended;
      }
      if (!all_ready_said && ready == envs_.size()) {
        std::fprintf(stderr, "vpf farm: %zu env(s) ready: --env-ids %s\n", envs_.size(), env_id_list().c_str());
        all_ready_said = true;
      }
      if (ended == envs_.size()) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    if (stop_requested()) {
      std::fprintf(stderr, "vpf farm: stopping %zu env(s)\n", envs_.size());
      children_.stop_all(3.0);
    }
    std::printf("vpf farm summary: %zu env(s), %d restart(s), %d failure(s); logs in %s\n", envs_.size(), restarts_,
                failures_, options_.log_dir.c_str());
    return given_up_ > 0 ? 1 : 0;
  }

 private:
  void start(FarmEnv& env) {
    std::vector<std::string> args = {"--mode", "env", "--env-id", std::to_string(env.env_id)};
    args.insert(args.end(), options_.sim_args.begin(), options_.sim_args.end());
    env.handle = children_.start("env" + std::to_string(env.env_id), "vpf-sim", args);
    env.started = Clock::now();
    env.reported_ready = false;
    if (!options_.quiet)
      std::fprintf(stderr, "vpf farm: env %u started, log %s\n", env.env_id, children_.log_file(env.handle).c_str());
  }

  void on_exit(FarmEnv& env) {
    const int code = children_.exit_code(env.handle);
    if (code == 0) {  // closed by its trainer
      if (!options_.quiet) std::fprintf(stderr, "vpf farm: env %u closed\n", env.env_id);
      env.ended = true;
      return;
    }
    ++failures_;
    std::string why = last_line_of(children_.log_file(env.handle), "error");
    if (why.empty()) why = last_line_of(children_.log_file(env.handle));
    std::fprintf(stderr, "vpf farm: env %u exited with code %d: %s\n", env.env_id, code, why.c_str());
    // One that fails at once (a bad option, a bad path) would fail again: no restart loop.
    const bool failed_at_start = Clock::now() - env.started < std::chrono::seconds(5) && !env.reported_ready;
    if (!options_.restart || failed_at_start) {
      env.ended = true;
      ++given_up_;
      return;
    }
    ++restarts_;
    ++env.restarts;
    std::fprintf(stderr, "vpf farm: restarting env %u (restart %d)\n", env.env_id, env.restarts);
    start(env);
  }

  std::string env_id_list() const {
    std::string list;
    for (const FarmEnv& env : envs_) list += (list.empty() ? "" : ",") + std::to_string(env.env_id);
    return list;
  }

  FarmOptions options_;
  ChildProcesses children_;
  std::vector<FarmEnv> envs_;
  int restarts_ = 0, failures_ = 0, given_up_ = 0;  // given up: failed and not restarted
};

}  // namespace
}  // namespace vpf::sim

int main(int argc, char** argv) {
  return vpf::run_command("vpf farm", [&] {
    vpf::CliArgs args("vpf farm",
                      "A sim farm on this host: N `vpf sim --mode env` with env ids K..K+N-1, for\n"
                      "`vpf train ppo --env-ids ...`. Other options go to every env (world, DDS).\n"
                      "  vpf farm --envs 4 [--first-env-id 0] [--restart] [--log-dir DIR] [sim options]");
    args.add_option("envs", "N", "how many env processes", "1");
    args.add_option("first-env-id", "K", "env id of the first; the others follow", "0");
    args.add_switch("restart", "start an env that fails again, with the same id (a trainer takes it back)");
    args.add_option("log-dir", "DIR", "one log per env here (default: /tmp/vpf-farm-PID)");
    vpf::add_dds_options(args);
    vpf::sim::add_sim_options(args);
    if (!args.parse(argc, argv)) return vpf::kExitOk;
    const vpf::sim::FarmOptions options = vpf::sim::farm_options_from(args);
    std::error_code error;
    std::filesystem::create_directories(options.log_dir, error);
    if (error) throw vpf::InputError("vpf farm: cannot create the log folder '" + options.log_dir + "'");
    vpf::install_stop_signals();
    vpf::sim::Farm farm(options);
    return farm.watch();
  });
}
