#pragma once
// The budgets of one demo run. `paper` is paper §4-§7 as written: SL-500 against
// SL-250 + PPO-250, 10 test runs. `quick` keeps the protocol (hybrid = SL-N + PPO-M
// against SL-2N, both from the same collected set) at budgets that finish in about
// 15 minutes on a 2-core machine; the figures behind them are in demo_profile.cc.
// `study` is quick's budgets with 5 training seeds per arm, every policy also evaluated on
// paths and workbenches no training used (extra_cells).
// `smoke` (hidden, for the test) is the smallest run that exercises every stage.

#include <cstdint>
#include <string>
#include <vector>

namespace vpf::demo {

struct DemoProfile {
  std::string name;
  // Collection: the sim's expert on the training path, both directions alternating.
  std::string train_path = "train";  // "train", "generated" (recipe general), or "smoke": a short CSV the demo writes
  // PPO's episodes: the training path even in the general recipe, because an episode is the
  // unit of PPO's budget (paper §6) and generated episodes are short (12 of them measured 654
  // steps: one buffer, all critic warm-up, the actor never moved).
  std::string ppo_path = "train";
  uint32_t collect_episodes = 2;
  uint64_t max_samples = 0;  // 0: every pair of those episodes
  // The training recipe (set_recipe): "paper" collects on the drawn workbench alone
  // (docs/paper.md §4);
  // "general" [ours] collects on generated paths, randomises the workbench per episode and adds
  // a corrective sample per step (the workbench also for PPO's env sims);
  // "paper-fixed" is "paper" with the paper's fixed camera heading and workbench-frame actions,
  // the actor given the previous step's direction (vpf train sl --direction-cue).
  std::string recipe = "paper";
  std::vector<std::string> collect_sim_args, env_sim_args;
  std::vector<std::string> camera_args;    // every sim and eval of the run (heading, action frame)
  std::vector<std::string> sl_extra_args;  // `vpf train sl`
  // SL-only trains 2 N epochs; its epoch-N checkpoint is where PPO starts (paper §6).
  int64_t sl_half_epochs = 250;
  int64_t ppo_epochs = 250;  // `vpf train ppo --epochs`
  int env_count = 2;         // `vpf sim --mode env` processes feeding PPO
  // Training seeds per arm [ours]: each seed collects, trains SL (and PPO from its own SL
  // start) and is evaluated; with 2 or more, metrics/seeds_table.md compares the arms on
  // one outcome per seed (mean ± 95 % CI, tests across seeds: vpf eval --seeds).
  int seeds = 1;
  // The first training seed [ours]: seeds first_seed .. first_seed + seeds - 1, so a study can
  // be extended (--first-seed 6 --seeds 5 after seeds 1-5) without redoing the first ones.
  int first_seed = 1;
  // Training passes of SL and PPO: fp32, or bf16 by CPU autocast (vpf train --precision) [ours].
  std::string precision = "fp32";
  std::vector<std::string> ppo_extra_args;      // e.g. a tiny buffer for the smoke run
  std::vector<std::string> collect_extra_args;  // --collect-args: for the expert sims, after the recipe's
  // Evaluation (paper §7): the test path, both directions.
  std::string eval_path = "test";  // or "smoke"
  int eval_runs = 10;
  // Further evaluation cells [ours]: paths and workbenches no training episode used (study:
  // uturn, sarcs, corners x the drawn workbench and randomised ones with camera noise SD 8).
  // Every policy runs on each; with 2 or more seeds each cell gets its across-seeds table.
  struct EvalCell {
    std::string name;                   // "uturn_unseen": in file names and headings
    std::string path;                   // built-in name or "smoke"
    std::vector<std::string> sim_args;  // e.g. --randomise --noise 8 --seed 1001
  };
  std::vector<EvalCell> extra_cells;
  // Expected wall time per stage on 2 cores (s), for the ETA; measured, see the .cc.
  double collect_s = 60, sl_s = 600, ppo_s = 600, eval_s = 180;
};

// Cells of the listed paths on the drawn workbench (except "test": the main cell) and on
// randomised, noisy workbenches no training episode saw.
std::vector<DemoProfile::EvalCell> generalisation_cells(const std::vector<std::string>& paths);

// "quick", "study", "paper" or "smoke"; throws UsageError for anything else.
DemoProfile profile_named(const std::string& name);

// `--ppo-args "--noise-m 0.005 --actor-lr 1e-5"`: options for every `vpf train ppo` of the
// run, after the profile's own (a later one wins). Split on spaces; `vpf train ppo` checks
// them (a preflight asks it before any stage). Throws UsageError for options that the demo
// sets itself (--init, --out, --env-ids, --epochs, --domain, --seed, --realism).
void add_ppo_args(DemoProfile& p, const std::string& text);

// `--collect-args "--corrective 1 --randomise-cell 0.3"`: options for every expert `vpf sim`
// that collects SL data, after the recipe's own. Throws UsageError for options the demo sets
// itself (--mode, --path, --episodes, --direction, --domain, --realism, --seed, --wait-*).
// `vpf sim` checks the rest when the collect stage starts it (a usage error ends the demo).
void add_collect_args(DemoProfile& p, const std::string& text);

// `--seeds K` on top of a profile (0 keeps the profile's); throws UsageError beyond 1..50.
// `--first-seed S` (1..10000) sets first_seed.
void override_seeds(DemoProfile& p, int64_t seeds, int64_t first_seed = 1);

// `--sl-half-epochs N` / `--ppo-epochs M` on top of a profile (0 keeps the profile's):
// SL-only then trains 2N epochs and the hybrid is SL-N + PPO-M. The stage estimates
// scale with the budgets. Throws UsageError beyond 100 000.
void override_budgets(DemoProfile& p, int64_t sl_half_epochs, int64_t ppo_epochs);

// `--precision fp32|bf16` on top of a profile: bf16 also shortens the SL and PPO stage
// estimates by the factors measured here. Throws UsageError for anything else.
void set_precision(DemoProfile& p, const std::string& precision);

// `--recipe paper|general|paper-fixed` (above); throws UsageError for anything else.
// `--recipe auto` (the default): general in the ideal cell, paper under a realism profile.
// Measured 2026-12-17 (docs/results/general_recipe_2026-12-17/, one seed each): the general
// recipe's SL-24 completed 80/80 runs over every unseen path and workbench in the ideal cell,
// and 0/80 in kr6-rsi, where the paper's recipe completes 60 % of the test runs.
std::string resolved_recipe(const std::string& recipe, bool ideal_cell);
void set_recipe(DemoProfile& p, const std::string& recipe);

// A user's own task [ours]: collection, PPO and evaluation on `path` (a built-in name or a
// CSV file, made absolute here), optionally resampled, on the drawn workbench or a photo
// (`workbench_args`: --workbench-image FILE --workbench-scale PX/M --workbench-origin C,R).
// The world options join camera_args: every sim and evaluation of the run gets them. Call
// after set_recipe; throws UsageError for a missing file, or a photo with the general recipe
// (whose randomised workbenches would replace it).
struct DemoTask {
  std::string path;                         // empty: the profile's paths
  std::string resample_m;                   // empty: as the file gives them
  std::vector<std::string> workbench_args;  // empty: the drawn workbench
};
void set_task(DemoProfile& p, const DemoTask& task);

// Names for people: "sl500" / "hybrid_sl250_ppo250".
std::string sl_only_name(const DemoProfile& p);
std::string hybrid_name(const DemoProfile& p);
// Table IV column names: "SL-500" / "Hybrid-250+250".
std::string sl_only_label(const DemoProfile& p);
std::string hybrid_label(const DemoProfile& p);

}  // namespace vpf::demo
