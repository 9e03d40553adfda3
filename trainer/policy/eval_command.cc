#include "trainer/policy/eval_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <memory>
#include <optional>

#include "pipeline/command_main.h"
#include "pipeline/conventions.h"
#include "pipeline/dds_options.h"
#include "pipeline/duration_text.h"
#include "pipeline/errors.h"
#include "pipeline/participant.h"
#include "pipeline/stop.h"
#include "sim_publisher/env/realism.h"
#include "task/path_spec.h"
#include "trainer/eval/eval_figures.h"
#include "trainer/policy/checkpoint_frame.h"
#include "trainer/policy/checkpoint_policy.h"
#include "trainer/policy/env_eval_runner.h"
#include "trainer/policy/eval_cli.h"
#include "trainer/policy/own_sim_env.h"
#include "trainer/policy/path_expert.h"
#include "trainer/report/eval_json.h"

namespace vpf::policy {
namespace {

namespace fs = std::filesystem;

// Fails now rather than after ten runs: the folder is created and the file opened.
void check_writable(const std::string& file, const std::string& flag) {
  std::error_code error;
  const fs::path parent = fs::path(file).parent_path();
  if (!parent.empty()) fs::create_directories(parent, error);
  std::ofstream probe(file, std::ios::app);
  if (error || !probe) throw InputError(flag + ": cannot write '" + file + "'");
}

std::string stat_line(const char* label, const report::Summary& s, const char* unit) {
  char text[200];
  if (s.n == 0) {
    std::snprintf(text, sizeof text, "  %-10s (no runs)\n", label);
  } else {
    std::snprintf(text, sizeof text, "  %-10s %8.2f ± %-7.2f  min–max %.2f–%.2f  median %.2f  IQR %.2f %s  (n = %zu)\n",
                  label, s.mean, std::isnan(s.sd) ? 0.0 : s.sd, s.min, s.max, s.median, s.iqr, unit, s.n);
  }
  return text;
}

}  // namespace

std::string format_eval_summary(const report::EvalResult& result) {
  const report::EvalSummary s = report::summarise(result);
  size_t completed = 0;
  for (const report::EvalRun& run : result.runs) completed += run.completed ? 1 : 0;
  std::string text = "vpf eval summary: " + result.policy + " on path " + result.path +
                     (result.workbench.empty() ? "" : " (workbench " + result.workbench + ")") + ", " +
                     std::to_string(result.runs.size()) + " runs\n";
  text += stat_line("error", s.error_mm, "mm");
  text += stat_line("duration", s.duration_s, "s (completed runs)");
  text += stat_line("energy", s.energy_j, "J (completed runs)");
  char line[120];
  std::snprintf(line, sizeof line, "  completed  %zu/%zu (%.0f %%)\n", completed, result.runs.size(),
                100.0 * s.completion_rate);
  return text + line;
}

namespace {

// A checkpoint as the eval policy, with its banner and the cell it learnt in.
struct LoadedPolicy {
  eval::Policy act;
  std::string action_frame, realism, conventions;
};

LoadedPolicy load_policy(const EvalRequest& request) {
  CheckpointPolicy loaded = load_checkpoint_policy(request.policy_file, request.threads);
  if (!request.quiet)
    std::fprintf(stderr, "vpf eval: %s (epoch %lld, %s, %s-frame actions, direction cue %s)\n  %s\n",
                 request.policy_file.c_str(), static_cast<long long>(loaded.epoch),
                 loaded.has_critic ? "actor + critic" : "actor", loaded.action_frame.c_str(),
                 loaded.direction_cue.c_str(), loaded.scaling_text.c_str());
  return {std::move(loaded.act), loaded.action_frame, loaded.realism, loaded.conventions};
}

// Runs alternate +x, -x (run_trace.h), one at a time so progress shows per run.
std::vector<eval::RunTrace> run_each(const EvalRequest& request,
                                     const std::function<eval::RunTrace(int, uint64_t)>& run_one) {
  const eval::EvalOptions& o = request.eval;
  std::vector<eval::RunTrace> traces;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < o.runs && !stop_requested(); ++i) {
    const int direction = o.direction != 0 ? o.direction : (i % 2 == 0 ? +1 : -1);
    traces.push_back(run_one(direction, o.seed + static_cast<uint64_t>(i)));
    const report::EvalRun& run = traces.back().run;
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!request.quiet)
      std::fprintf(stderr,
                   "vpf eval: run %d/%d %s seed %llu: %s, mean error %.2f mm, %.2f s, %.0f J, %u steps  "
                   "[%s elapsed, ETA %s]\n",
                   i + 1, o.runs, run.direction.c_str(), static_cast<unsigned long long>(run.seed),
                   run.completed ? "completed" : run.end_reason.c_str(), run.mean_error_mm, run.duration_s,
                   run.energy_j, run.steps, duration_text(wall_s).c_str(),
                   duration_text(wall_s / (i + 1) * (o.runs - i - 1)).c_str());
  }
  if (stop_requested()) throw InputError("stopped by a signal after " + std::to_string(traces.size()) + " run(s)");
  return traces;
}

// The JSON, the summary and the figures, alike for both modes. `file_order` is the path in
// file order (+x): the figures place both directions along it.
int report_runs(const EvalRequest& request, report::EvalResult result, const std::vector<eval::RunTrace>& traces,
                const task::Path& file_order) {
  if (!request.json_file.empty()) report::write_eval_json(result, request.json_file);
  std::fputs(format_eval_summary(result).c_str(), stdout);
  if (result.inference.n > 0)
    std::printf("  inference  p50 %.2f ms, p99 %.2f ms, max %.2f ms per step (%llu steps)\n", result.inference.p50_ms,
                result.inference.p99_ms, result.inference.max_ms, static_cast<unsigned long long>(result.inference.n));
  if (result.env_step.n > 0)
    std::printf("  env step   p50 %.2f ms, p99 %.2f ms, max %.2f ms from action to answer (%llu steps)\n",
                result.env_step.p50_ms, result.env_step.p99_ms, result.env_step.max_ms,
                static_cast<unsigned long long>(result.env_step.n));
  if (!request.json_file.empty()) std::printf("  json       %s\n", request.json_file.c_str());
  if (!request.plots_dir.empty()) {
    const eval::EvalFigureFiles files =
        eval::write_eval_figures(file_order, traces, request.plots_dir, request.plots_prefix);
    for (const std::string& file : {files.trajectory, files.error, files.power_plus_x, files.power_minus_x})
      if (!file.empty()) std::printf("  figure     %s\n", file.c_str());
  }
  return kExitOk;
}

// The path the env runs, in file order (+x), as it loads it: for the figures, and with the
// env's resampling and smoothing (vpf eval's own sim: the options given) for the expert.
task::PathOptions env_path_options(const EvalRequest& request) {
  task::PathOptions options;
  if (request.drive_env) return options;  // another env's own options are not known here
  options.resample_spacing_m = request.eval.sim.resample_spacing_m;
  options.smoothing_weight = request.eval.sim.smoothing_weight;
  return options;
}

// The checkpoint against the world vpf eval's own sim will build, before it starts: the sim
// would refuse the resets too, but this error says which options to give.
void check_world_conventions(const std::string& policy_text, const EvalRequest& request) {
  if (policy_text.empty()) return;  // a checkpoint from data without vpf/env_info
  const Conventions policy = conventions_from_text(policy_text, "checkpoint '" + request.policy_file + "'");
  const Conventions world = sim::sim_conventions(request.eval.sim);
  const std::string mismatch = convention_mismatch(policy, world);
  if (!mismatch.empty())
    throw InputError("checkpoint '" + request.policy_file +
                     "' was trained under other conventions than this eval's "
                     "sim: " +
                     mismatch + "; give vpf eval the sim options it was trained with (" + to_text(policy) + ")");
}

// The policy of each run: the checkpoint's, or the path's expert (a fresh one per run).
struct RunPolicies {
  std::function<StepPolicy(int direction, uint64_t seed)> for_run;
  msg::ActionFrame frame = msg::FRAME_WORKBENCH;
  std::string realism, conventions;  // the checkpoint's cell and conventions ("" for the expert)
};

// `file_order`: the path as loaded for seed 0, reused for every run unless the spec
// names a path per seed ("generated").
RunPolicies run_policies(const EvalRequest& request, const task::Path& file_order) {
  RunPolicies p;
  if (request.expert) {
    const task::PathOptions options = env_path_options(request);
    p.for_run = [spec = request.eval.path, options, &file_order](int direction, uint64_t seed) -> StepPolicy {
      if (task::resolved_path_spec(spec, seed) == task::resolved_path_spec(spec, 0))
        return PathExpert(task::in_direction(file_order, direction));
      return path_expert_for(spec, options, direction, seed);
    };
    return p;
  }
  LoadedPolicy loaded = load_policy(request);
  p.frame = loaded.action_frame == "camera" ? msg::FRAME_CAMERA : msg::FRAME_WORKBENCH;
  p.realism = loaded.realism;
  p.conventions = loaded.conventions;
  if (!request.drive_env) {
    check_action_frame(loaded.action_frame, request.eval.sim.camera_frame_actions, request.policy_file);
    check_world_conventions(loaded.conventions, request);
    // Evaluating in another cell than the one trained in is a real experiment (sim-to-real
    // in miniature), so it is said, not refused.
    const std::string cell = request.eval.sim.realism.name;
    if (p.realism.substr(0, p.realism.find(':')) != cell)
      std::fprintf(stderr, "vpf eval: note: %s learnt in the '%s' cell and is evaluated in '%s' (--realism)\n",
                   request.policy_file.c_str(), p.realism.c_str(), cell.c_str());
  }
  p.for_run = [act = image_policy(std::move(loaded.act))](int, uint64_t) { return act; };
  return p;
}

// Every run against one env over DDS: env K given with --drive-env, or vpf eval's own
// `vpf sim --mode env` child. What only DDS costs is hidden where it can be: the child starts
// and this process's participant is built (~0.2 s: its shared-memory segment) while the
// checkpoint loads, and the child exits while this participant is torn down.
int run_against_env(const EvalRequest& request, const DdsOptions& dds) {
  eval::check_eval_options(request.eval);
  const task::Path file_order =
      task::load_task_path(task::resolved_path_spec(request.eval.path, 0), env_path_options(request));
  std::optional<OwnSimEnv> own_sim;
  if (!request.drive_env) own_sim.emplace(request.own_sim_args);
  std::future<std::unique_ptr<Participant>> joining =
      std::async(std::launch::async, [&dds] { return std::make_unique<Participant>(dds); });
  RunPolicies policies = run_policies(request, file_order);
  int exit_code = kExitOk;
  {
    const std::unique_ptr<Participant> participant = joining.get();
    if (own_sim) own_sim->wait_ready(request.env_wait_s);
    DriveEnvOptions options;
    options.env_id = request.drive_env ? *request.drive_env : own_sim->env_id();
    options.path = request.eval.path;
    options.max_steps = request.eval.max_steps;
    options.frame = policies.frame;
    options.wait_timeout_s = request.env_wait_s;
    options.checkpoint = request.expert ? "the expert" : request.policy_file;
    options.policy_conventions = policies.conventions;
    options.fresh_env = own_sim.has_value();
    const std::string env_text = own_sim ? "vpf eval's own vpf sim --mode env"
                                         : "env " + std::to_string(options.env_id) + " on DDS domain " +
                                               std::to_string(participant->options().domain_id);
    if (!request.quiet && !own_sim) std::fprintf(stderr, "vpf eval: waiting for %s\n", env_text.c_str());
    EnvEvalRunner runner(*participant, options);
    if (!runner.conventions_note().empty() && !request.quiet && !request.expert)  // the expert has none
      std::fprintf(stderr, "vpf eval: note: %s\n", runner.conventions_note().c_str());
    const std::vector<eval::RunTrace> traces = run_each(request, [&](int direction, uint64_t seed) {
      if (own_sim) own_sim->check_running();
      return runner.run_one(policies.for_run(direction, seed), direction, seed);
    });
    if (request.close_env || own_sim) runner.close_env();
    report::EvalResult result = eval::to_eval_result(request.eval, traces);
    if (own_sim) result.realism = sim::describe(request.eval.sim.realism);
    result.policy_realism = request.expert ? result.realism : policies.realism;
    result.env = env_text;
    if (!request.expert) result.inference = report::latency_of(runner.inference_ms());
    result.env_step = report::latency_of(runner.env_step_ms());
    exit_code = report_runs(request, result, traces, file_order);
  }  // the runner and the participant go while the child exits
  if (own_sim) own_sim->finish();
  return exit_code;
}

}  // namespace

int run_eval_command(int argc, const char* const* argv) {
  CliArgs args("vpf eval",
               "Closed-loop evaluation of a policy (paper §7), no exploration noise, over DDS: against its own\n"
               "`vpf sim --mode env` child, or a running env (--drive-env K: vpf sim --mode env, or vpf gateway).\n"
               "  vpf eval --policy out/sl/actor_sl_epoch0500.ckpt --runs 10 --json sl500.json --plots plots/\n"
               "  vpf eval --policy CKPT --drive-env 0 --domain 7 --path test --runs 10 --json robot.json\n"
               "  vpf eval --expert --path FILE.csv --runs 2 --json expert.json      (oracle: ~0 mm)\n"
               "  vpf eval compare A.json B.json [--names SL-500,Hybrid]            (Table IV, p-values)\n"
               "  vpf eval table [--baseline SL] 'SL|test=a.json' 'Hybrid|test=b.json' ...  (a grid of many)\n"
               "  vpf eval seeds [--baseline SL] 'SL=a1.json,a2.json' 'Hybrid=b1.json,b2.json'  (across seeds)\n"
               "Defaults: --path test --direction both (runs alternate +x, -x); the vpf sim options\n"
               "below shape eval's own sim and must match how the policy was trained (--action-frame).");
  add_eval_options(args);
  if (!args.parse(argc, argv)) return kExitOk;
  const EvalRequest request = eval_request_from(args);
  install_stop_signals();
  if (!request.json_file.empty()) check_writable(request.json_file, "--json");
  if (!request.plots_dir.empty()) {
    std::error_code error;
    fs::create_directories(request.plots_dir, error);
    if (error) throw InputError("--plots: cannot create folder '" + request.plots_dir + "': " + error.message());
  }
  return run_against_env(request, dds_options_from(args, "vpf eval"));
}

}  // namespace vpf::policy
