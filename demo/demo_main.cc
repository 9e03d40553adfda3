// vpf demo: the whole method on one machine as separate processes over DDS (demo_run.h):
// collect expert data, train SL-only and hybrid, evaluate both, print Table IV.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "demo/demo_run.h"
#include "pipeline/cli_args.h"
#include "pipeline/command_main.h"
#include "pipeline/stop.h"
#include "sim_publisher/env/realism.h"

int main(int argc, char** argv) {
  return vpf::run_command("vpf demo", [&] {
    vpf::CliArgs args("vpf demo",
                      "The main job: collect expert data over DDS, train SL-only and hybrid (SL + PPO),\n"
                      "evaluate both on the test path and print Table IV. Every component is its own\n"
                      "process (vpf record, vpf sim, vpf train, vpf eval), logged to DIR/logs/.\n"
                      "  vpf demo --out out/demo                 (~15 min on 2 cores)\n"
                      "  vpf demo --out out/paper --profile paper  (SL-500 vs SL-250 + PPO-250: hours)");
    const char* env_domain = std::getenv("VPF_DOMAIN");
    args.add_option("out", "DIR", "run folder: recordings/, checkpoints/, metrics/, plots/, logs/, report.md",
                    "out/demo");
    args.add_option("profile", "quick|study|paper",
                    "budgets: quick (~15 min, 1 seed), study (quick's budgets, 5 seeds per arm, also on unseen paths "
                    "and workbenches; ~75 min) or the "
                    "paper's (500 / 250 + 250)",
                    "quick");
    args.add_option("seeds", "K", "training seeds per arm (0: the profile's); 2 or more add metrics/seeds_table.md",
                    "0");
    args.add_option("first-seed", "S",
                    "first training seed: seeds S .. S+K-1, to extend a study without redoing its first seeds", "1");
    args.add_option("domain", "N", "DDS domain of every child (or VPF_DOMAIN)", env_domain ? env_domain : "42");
    args.add_option("threads", "N", "libtorch threads of the trainers (the default is this machine's core count)",
                    std::to_string(std::max(1u, std::thread::hardware_concurrency())));
    args.add_option("sl-half-epochs", "N",
                    "SL-only trains 2N epochs, the hybrid starts PPO at epoch N (0: the profile's)", "0");
    args.add_option("ppo-epochs", "M", "PPO episodes of the hybrid (0: the profile's)", "0");
    args.add_switch("skip-ppo", "run the SL half only (collect, SL, eval): no hybrid, no Table IV");
    args.add_option("ppo-args", "\"OPTIONS\"",
                    "extra options for vpf train ppo, e.g. \"--noise-m 0.005 --actor-lr 1e-5\" (vpf train ppo --help)");
    args.add_option("collect-args", "\"OPTIONS\"",
                    "extra options for the expert vpf sim that collects SL data, e.g. \"--corrective 1 "
                    "--randomise-cell 0.3\" (vpf sim --help)");
    args.add_option(
        "recipe", "auto|paper|general|paper-fixed",
        "training data: paper (the training path on the drawn workbench, docs/paper.md §4) or general [ours]: a "
        "generated path per episode, randomised workbenches and corrective samples (docs/variants.md); auto: "
        "general in the ideal cell, paper under --realism (where general was measured to fail); paper-fixed: "
        "paper with the paper's fixed camera heading, workbench-frame actions and the previous step's "
        "direction as the actor's cue (README, Which way is forward?)",
        "auto");
    args.add_option("precision", "auto|fp32|bf16",
                    "training passes of vpf train sl and ppo: fp32, or bf16 by CPU autocast (about 2x faster here, "
                    "same closed-loop error across 5 seeds); auto: bf16 where the CPU has native bfloat16",
                    "auto");
    args.add_option("path", "NAME|FILE.csv",
                    "your own task: collect, train PPO and evaluate on this path (a built-in name or a CSV file, "
                    "header x_m,y_m; vpf sim --help) instead of the paper's training and test paths");
    args.add_option("resample", "M", "resample the path to this spacing in metres (0.012 for a sparse CSV file)");
    args.add_option("workbench-image", "FILE",
                    "a top-down photo of your workbench as every simulation's texture (README, Use a photo of your "
                    "workbench: --workbench-scale, --workbench-origin)");
    args.add_option("workbench-scale", "PX/M", "pixels per metre of --workbench-image", "1000");
    args.add_option("workbench-origin", "COL,ROW",
                    "the pixel of the workbench origin in --workbench-image (rows grow downwards)", "0,0");
    args.add_option("realism", "NAME[:KEY=V,..]",
                    "realism profile of every simulation (collection, PPO envs, evaluation); 'help' lists them",
                    "ideal");
    if (!args.parse(argc, argv)) return vpf::kExitOk;

    vpf::demo::DemoOptions options;
    options.out_dir = args.get("out");
    options.profile = vpf::demo::profile_named(args.get("profile"));
    vpf::demo::override_budgets(options.profile, args.get_int("sl-half-epochs"), args.get_int("ppo-epochs"));
    vpf::demo::override_seeds(options.profile, args.get_int("seeds"), args.get_int("first-seed"));
    vpf::demo::add_ppo_args(options.profile, args.get("ppo-args"));
    vpf::demo::add_collect_args(options.profile, args.get("collect-args"));
    vpf::demo::set_precision(options.profile, args.get("precision"));
    const int64_t domain = args.get_int("domain");
    if (domain < 0 || domain > 232)
      throw vpf::UsageError("option '--domain' must be in [0, 232], got '" + args.get("domain") + "'");
    options.domain = static_cast<uint32_t>(domain);
    const int64_t threads = args.get_int("threads");
    if (threads < 1 || threads > 256)
      throw vpf::UsageError("option '--threads' must be in [1, 256], got '" + args.get("threads") + "'");
    options.threads = static_cast<int>(threads);
    options.skip_ppo = args.get_switch("skip-ppo");
    options.realism = args.get("realism");
    if (options.realism == "help") {
      std::fputs(vpf::sim::realism_help_text().c_str(), stdout);
      return vpf::kExitOk;
    }
    // One UsageError before any child starts.
    const bool ideal_cell = vpf::sim::parse_realism(options.realism).is_ideal();
    // A photo of the user's workbench: the drawn-workbench recipe, unless one is asked for.
    const std::string recipe =
        args.has("workbench-image") && args.get("recipe") == "auto" ? "paper" : args.get("recipe");
    vpf::demo::set_recipe(options.profile, vpf::demo::resolved_recipe(recipe, ideal_cell));
    vpf::demo::DemoTask task;
    task.path = args.get("path");
    task.resample_m = args.get("resample");
    if (args.has("workbench-image"))
      task.workbench_args = {"--workbench-image",         args.get("workbench-image"), "--workbench-scale",
                             args.get("workbench-scale"), "--workbench-origin",        args.get("workbench-origin")};
    vpf::demo::set_task(options.profile, task);
    options.bin_dir = vpf::own_bin_dir();
    options.command_line = "vpf demo";
    for (int i = 1; i < argc; ++i) options.command_line += std::string(" ") + argv[i];
    vpf::install_stop_signals();  // Ctrl-C: the stage loop stops every child, then exits 1
    vpf::demo::DemoRun run(options);
    run.run();
    return vpf::kExitOk;
  });
}
