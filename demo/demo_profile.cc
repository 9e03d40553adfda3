#include "demo/demo_profile.h"

#include <filesystem>

#include <sstream>

#include "pipeline/cpu_features.h"
#include "pipeline/errors.h"
#include "pipeline/log.h"

namespace vpf::demo {

std::vector<DemoProfile::EvalCell> generalisation_cells(const std::vector<std::string>& paths) {
  // Training episodes (collection, PPO envs) use seeds below 1000 * (seeds + 1); 1001 and up
  // with --randomise are workbenches none of them saw (as scripts/variants.sh).
  const std::vector<std::string> unseen = {"--randomise", "--noise", "8", "--seed", "100001"};
  std::vector<DemoProfile::EvalCell> cells;
  for (const std::string& path : paths) {
    if (path != "test") cells.push_back({path + "_drawn", path, {}});
    cells.push_back({path + "_unseen", path, unseen});
  }
  return cells;
}

DemoProfile profile_named(const std::string& name) {
  DemoProfile p;
  p.name = name;
  if (name == "paper") {
    // paper §4 (500 epochs, checkpoint 250), §5/§6 (PPO 250), §7 (10 runs on the test path).
    // Hours on 2 cores; the stage estimates only feed the ETA.
    p.sl_s = 500 * 60.0;
    p.ppo_s = 250 * 90.0;
    p.eval_s = 300;
    return p;
  }
  if (name == "quick" || name == "study") {
    // About 15 minutes on 2 cores (measured 2025-12-14, other builds sharing the cores):
    // collecting both directions of the training path = 722 pairs in ~6 s; SL at 12-41
    // samples/s = 16-53 s per epoch (~20 s typical). The SL loss leaves its plateau between
    // epochs 6 and 8: SL-6 and SL-8 actors lost the test path in every run (42 / 14 mm,
    // 0/10), SL-12 and SL-16 completed all 10 (0.6 / 0.5 mm). With N = 8 the whole demo
    // took 6m54s but PPO started from a policy that leaves the line after ~75 steps (one
    // PPO update, weights moved 0.002). N = 12 starts PPO from an actor that follows the
    // line, so its episodes are full (362 steps) and PPO gets ~4 updates of 1024
    // transitions (~80 s each): ~8 min SL + ~6 min PPO + ~15 s eval.
    p.collect_episodes = 2;
    p.sl_half_epochs = 12;
    p.ppo_epochs = 12;
    p.eval_runs = 10;
    p.collect_s = 10, p.sl_s = 24 * 20.0, p.ppo_s = 360, p.eval_s = 20;
    // study: the same per seed, 5 seeds per arm, so the arms compare across seeds, and every
    // policy also on three paths and a workbench that no training episode used.
    if (name == "study") {
      p.seeds = 5;
      p.extra_cells = generalisation_cells({"test", "uturn", "sarcs", "corners"});
    }
    return p;
  }
  if (name == "smoke") {
    // Every stage once, as small as it goes: a 30-waypoint path, 2 SL epochs, one PPO
    // update, 2 runs.
    p.train_path = p.eval_path = p.ppo_path = "smoke";
    p.collect_episodes = 2;
    p.sl_half_epochs = 1;
    p.ppo_epochs = 1;
    p.env_count = 1;
    p.ppo_extra_args = {"--buffer-size", "32", "--minibatch-size", "16", "--update-epochs", "1"};
    p.eval_runs = 2;
    p.extra_cells = generalisation_cells({"test"});  // one unseen-workbench cell, on the smoke path
    p.extra_cells[0] = {"smoke_unseen", "smoke", p.extra_cells[0].sim_args};
    p.collect_s = 10, p.sl_s = 15, p.ppo_s = 30, p.eval_s = 10;
    return p;
  }
  throw UsageError("option '--profile' must be quick, study or paper, got '" + name + "'");
}

void add_ppo_args(DemoProfile& p, const std::string& text) {
  std::istringstream in(text);
  for (std::string arg; in >> arg;) {
    for (const char* own :
         {"--init", "--resume", "--out", "--env-ids", "--epochs", "--domain", "--seed", "--realism", "--path"})
      if (arg == own || arg.rfind(std::string(own) + "=", 0) == 0)
        throw UsageError("option '--ppo-args': " + arg + " is set by the demo itself");
    p.ppo_extra_args.push_back(arg);
  }
}

void add_collect_args(DemoProfile& p, const std::string& text) {
  std::istringstream in(text);
  for (std::string arg; in >> arg;) {
    for (const char* own : {"--mode", "--path", "--episodes", "--direction", "--domain", "--realism", "--seed",
                            "--wait-subscribers", "--wait-timeout"})
      if (arg == own || arg.rfind(std::string(own) + "=", 0) == 0)
        throw UsageError("option '--collect-args': " + arg + " is set by the demo itself");
    p.collect_extra_args.push_back(arg);
  }
}

void override_seeds(DemoProfile& p, int64_t seeds, int64_t first_seed) {
  if (seeds < 0 || seeds > 50) throw UsageError("option '--seeds' must be in [1, 50], got " + std::to_string(seeds));
  if (first_seed < 1 || first_seed > 10000)
    throw UsageError("option '--first-seed' must be in [1, 10000], got " + std::to_string(first_seed));
  if (seeds > 0) p.seeds = static_cast<int>(seeds);
  p.first_seed = static_cast<int>(first_seed);
}

void override_budgets(DemoProfile& p, int64_t sl_half_epochs, int64_t ppo_epochs) {
  constexpr int64_t kMaxEpochs = 100000;
  if (sl_half_epochs < 0 || sl_half_epochs > kMaxEpochs)
    throw UsageError("option '--sl-half-epochs' must be in [0, 100000], got " + std::to_string(sl_half_epochs));
  if (ppo_epochs < 0 || ppo_epochs > kMaxEpochs)
    throw UsageError("option '--ppo-epochs' must be in [0, 100000], got " + std::to_string(ppo_epochs));
  if (sl_half_epochs > 0) {
    p.sl_s *= static_cast<double>(sl_half_epochs) / static_cast<double>(p.sl_half_epochs);
    p.sl_half_epochs = sl_half_epochs;
  }
  if (ppo_epochs > 0) {
    p.ppo_s *= static_cast<double>(ppo_epochs) / static_cast<double>(p.ppo_epochs);
    p.ppo_epochs = ppo_epochs;
  }
}

void set_precision(DemoProfile& p, const std::string& requested) {
  if (requested != "auto" && requested != "fp32" && requested != "bf16")
    throw UsageError("option '--precision' must be auto, fp32 or bf16, got '" + requested + "'");
  // auto: bf16 where the CPU has it natively (as vpf train decides; trainer/nets/precision.h).
  const std::string precision = requested != "auto" ? requested : cpu_has_native_bf16() ? "bf16" : "fp32";
  p.precision = precision;
  if (precision == "bf16" && !cpu_has_native_bf16()) {
    log_warning(emulated_bf16_warning());
    p.sl_s *= kEmulatedBf16Slowdown;
    p.ppo_s *= kEmulatedBf16Slowdown;
  } else if (precision == "bf16") {
    // Measured 2026-12-17 on 2 cores, kr6-rsi: an SL epoch of 723 pairs 9.4 s (fp32 ~18 s).
    p.sl_s *= 0.52;
    p.ppo_s *= 0.6;
  }
}

std::string resolved_recipe(const std::string& recipe, bool ideal_cell) {
  if (recipe == "auto") return ideal_cell ? "general" : "paper";
  return recipe;
}

void set_recipe(DemoProfile& p, const std::string& recipe) {
  if (recipe != "paper" && recipe != "general" && recipe != "paper-fixed")
    throw UsageError("option '--recipe' must be paper, general or paper-fixed, got '" + recipe + "'");
  p.recipe = recipe;
  p.collect_sim_args.clear();
  p.env_sim_args.clear();
  p.camera_args.clear();
  p.sl_extra_args.clear();
  if (recipe == "paper-fixed") {
    // One image of a line does not say which way to travel with a fixed heading; the cue does
    // (README, "Which way is forward?": SL-24 test MAE and test-path runs with and without it).
    p.camera_args = {"--heading", "fixed", "--action-frame", "workbench"};
    p.sl_extra_args = {"--direction-cue", "previous-step"};
  }
  if (p.train_path == "generated") {  // back to the paper's data
    p.train_path = "train";
    p.collect_episodes = 2;
  }
  if (recipe == "general") {
    // Measured (docs/variants.md; one seed, ideal cell): randomised + corrective SL-16 completed
    // 38/40 runs on unseen workbenches against 24/40 for the drawn-bench recipe, and matched
    // SL-48 on the drawn bench. The corrective samples double the pairs (and SL's time).
    p.collect_sim_args = {"--randomise", "--corrective", "1"};
    p.env_sim_args = {"--randomise"};
    // A new generated path per episode (lines, arcs of 5-30 cm, corners) instead of the one
    // training path (PPO keeps the training path: ppo_path): 8 episodes gave 514 on-path pairs (+ as many corrective)
    // against the training path's 722, and SL epochs of 14 s against 9.4 s (bf16, measured 2026-12-17). The smoke
    // profile keeps its short path (its pairs simply double).
    if (p.train_path == "train") {
      p.train_path = "generated";
      p.collect_episodes = 8;
      p.sl_s *= 1.5;
    } else {
      p.sl_s *= 2;
    }
  }
}

void set_task(DemoProfile& p, const DemoTask& task) {
  if (!task.workbench_args.empty() && p.recipe == "general")
    throw UsageError(
        "--recipe general randomises the workbench of every episode, which would hide --workbench-image: "
        "give --recipe paper (or paper-fixed)");
  if (!task.path.empty()) {
    const bool is_file = task.path.find('/') != std::string::npos || task.path.find(".csv") != std::string::npos;
    std::string path = task.path;
    if (is_file) {
      std::error_code error;
      if (!std::filesystem::is_regular_file(task.path, error))
        throw UsageError("option '--path': no such path file '" + task.path + "'");
      path = std::filesystem::absolute(task.path).string();  // the children run in other folders
    }
    p.train_path = p.ppo_path = p.eval_path = path;
  }
  if (!task.resample_m.empty()) p.camera_args.insert(p.camera_args.end(), {"--resample", task.resample_m});
  for (size_t i = 0; i < task.workbench_args.size(); ++i) {
    std::string value = task.workbench_args[i];
    if (i > 0 && task.workbench_args[i - 1] == "--workbench-image") {
      std::error_code error;
      if (!std::filesystem::is_regular_file(value, error))
        throw UsageError("option '--workbench-image': no such file '" + value + "'");
      value = std::filesystem::absolute(value).string();
    }
    p.camera_args.push_back(value);
  }
}

std::string sl_only_name(const DemoProfile& p) { return "sl" + std::to_string(2 * p.sl_half_epochs); }
std::string hybrid_name(const DemoProfile& p) {
  return "hybrid_sl" + std::to_string(p.sl_half_epochs) + "_ppo" + std::to_string(p.ppo_epochs);
}
std::string sl_only_label(const DemoProfile& p) { return "SL-" + std::to_string(2 * p.sl_half_epochs); }
std::string hybrid_label(const DemoProfile& p) {
  return "Hybrid-" + std::to_string(p.sl_half_epochs) + "+" + std::to_string(p.ppo_epochs);
}

}  // namespace vpf::demo
