// Evaluation runs per minute: `vpf eval` as users run it (its own `vpf sim --mode env` child,
// driven over DDS) against the same runs in an in-process SimWorld (trainer/eval/
// eval_runner.h, the loop eval used before it went over DDS), same policy, path, runs and
// seeds, in the same run of this program. Wall time includes start-up on both sides (the
// in-process side: building the world and loading the checkpoint; the DDS side: the whole
// command, child start and DDS discovery included). Prints, no pass/fail.
//   vpf_bench_eval_runs [--policy CKPT] [--runs N] [--path SPEC] [--domain D]
// Without --policy the path's expert drives (no inference: the transport's worst case).
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "pipeline/cli_args.h"
#include "pipeline/command_main.h"
#include "pipeline/errors.h"
#include "sim_publisher/env/sim_world.h"
#include "trainer/eval/eval_runner.h"
#include "trainer/policy/checkpoint_policy.h"

using namespace vpf;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

int exit_code_of(const std::vector<std::string>& args, bool quiet = false) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (quiet) {
      const int null_fd = open("/dev/null", O_WRONLY);
      dup2(null_fd, STDOUT_FILENO);
    }
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

// The in-process loop with the same policy: wall seconds for every run.
double in_process_s(const std::string& policy_file, const std::string& path, int runs) {
  const auto start = Clock::now();
  eval::EvalOptions options;
  options.path = path;
  options.runs = runs;
  options.sim.quiet = true;
  std::optional<policy::CheckpointPolicy> loaded;
  if (!policy_file.empty()) {
    loaded = policy::load_checkpoint_policy(policy_file, 1);
    options.sim.camera_frame_actions = loaded->action_frame == "camera";
  }
  eval::EvalRunner runner(options);
  eval::Policy act = loaded ? loaded->act : eval::Policy([&runner, &options](const uint8_t*, const Eigen::Vector2d&) {
    return runner.world().expert_step(options.sim.camera_frame_actions);
  });
  std::vector<double> inference_ms;  // the policy's time per step, as vpf eval's JSON reports it
  const eval::Policy timed = [&](const uint8_t* rgb, const Eigen::Vector2d& previous) {
    const auto t = Clock::now();
    const Eigen::Vector2d step = act(rgb, previous);
    inference_ms.push_back(since(t) * 1e3);
    return step;
  };
  const std::vector<eval::RunTrace> traces = runner.run_all(timed);
  std::sort(inference_ms.begin(), inference_ms.end());
  if (!inference_ms.empty() && !policy_file.empty())
    std::printf("  in-process   inference p50 %.2f ms per step (%zu steps)\n", inference_ms[inference_ms.size() / 2],
                inference_ms.size());
  double error_mm = 0;
  for (const auto& t : traces) error_mm += t.run.mean_error_mm / traces.size();
  std::printf("  in-process   %d runs, mean error %.3f mm\n", runs, error_mm);
  return since(start);
}

}  // namespace

int main(int argc, char** argv) {
  return run_command("vpf_bench_eval_runs", [&] {
    CliArgs args("vpf_bench_eval_runs", "vpf eval over DDS (its own vpf sim --mode env) vs the in-process loop.");
    args.add_option("policy", "CKPT", "checkpoint to evaluate (default: the path's expert)");
    args.add_option("runs", "N", "runs per side", "6");
    args.add_option("path", "SPEC", "path", "test");
    args.add_option("domain", "D", "DDS domain of vpf eval's own sim", "207");
    if (!args.parse(argc, argv)) return 0;
    const std::string policy_file = args.get("policy");
    const int runs = static_cast<int>(args.get_int("runs"));
    const std::string path = args.get("path");
    std::printf("eval runs per minute, %d runs on path '%s', %s\n", runs, path.c_str(),
                policy_file.empty() ? "the expert" : policy_file.c_str());

    const double local_s = in_process_s(policy_file, path, runs);
    const std::string bin = std::string(VPF_BIN_DIR);
    const std::string json = "/tmp/vpf_bench_eval_runs_" + std::to_string(getpid()) + ".json";
    std::vector<std::string> cmd = {bin + "/vpf-eval", "--runs",   std::to_string(runs), "--path", path,
                                    "--quiet",         "--domain", args.get("domain"),   "--json", json};
    if (policy_file.empty())
      cmd.push_back("--expert");
    else
      cmd.insert(cmd.end(), {"--policy", policy_file});
    const auto start = Clock::now();
    const int code = exit_code_of(cmd);  // its summary goes to our stdout, after ours
    const double dds_s = since(start);
    if (code != 0) throw InputError("vpf eval exited with code " + std::to_string(code));
    std::remove(json.c_str());

    // What any vpf eval command pays before its first run, in-process or not: exec and
    // loading libtorch's libraries (`vpf eval --help` loads them and stops).
    const auto help_start = Clock::now();
    exit_code_of({bin + "/vpf-eval", "--help"}, true);
    const double exec_s = since(help_start);

    const double local_per_min = runs / local_s * 60, dds_per_min = runs / dds_s * 60;
    const double command_per_min = runs / (local_s + exec_s) * 60;
    std::printf("  in-process   %6.1f runs/min  (%.1f s)\n", local_per_min, local_s);
    std::printf("  + exec       %6.1f runs/min  (%.1f s: as a command, + %.2f s to start vpf-eval)\n", command_per_min,
                local_s + exec_s, exec_s);
    std::printf("  over DDS     %6.1f runs/min  (%.1f s, vpf eval + its vpf sim --mode env)\n", dds_per_min, dds_s);
    std::printf("  ratio        %.2f of in-process, %.2f of in-process as a command\n", dds_per_min / local_per_min,
                dds_per_min / command_per_min);
    return 0;
  });
}
