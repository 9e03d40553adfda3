#include "trainer/learning/hybrid_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>

#include "pipeline/cli_args.h"
#include "pipeline/command_main.h"
#include "pipeline/errors.h"
#include "pipeline/stop.h"
#include "trainer/learning/ppo_command.h"
#include "trainer/learning/ppo_config.h"
#include "trainer/learning/sl_command.h"

namespace vpf::trainer {
namespace {

// Switches take no value: SL's and the trainer's own, plus PPO's from its option table.
bool is_switch(const std::string& name) {
  const auto& ppo = ppo_switch_names();
  return name == "quiet" || name == "no-status" || std::find(ppo.begin(), ppo.end(), name) != ppo.end();
}
// Options both trainers take: the DDS and process ones, and every PPO option its table marks
// `shared` (--seed, --realism, --precision; --epochs is split into --sl/--ppo-epochs).
const std::set<std::string> kBoth = {"domain",  "dds-profile",  "dds-profiles", "discovery-servers",
                                     "threads", "wait-timeout", "quiet",        "no-status"};
bool for_both(const std::string& name) {
  const auto& shared = ppo_shared_option_names();
  return kBoth.count(name) || std::find(shared.begin(), shared.end(), name) != shared.end();
}

int run_with(const std::vector<std::string>& args, int (*command)(int, const char* const*)) {
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  return command(static_cast<int>(argv.size()), argv.data());
}

void print_help() {
  CliArgs a("vpf train hybrid",
            "Hybrid learning (paper §6): supervised learning to --sl-epochs, then PPO from that checkpoint.\n"
            "Needs a `vpf sim --mode expert` (or `vpf replay`) for the SL collection and `vpf sim --mode env`\n"
            "processes (--env-ids) for PPO, on the same domain. Other options are passed on: PPO's own\n"
            "(vpf train ppo --help) to PPO; --domain, --threads, --seed, --realism, --precision, --wait-timeout,\n"
            "--quiet, --no-status to both; the rest (collection and SL training: vpf train sl --help) to SL.\n"
            "Leaves DIR/sl/actor_sl_epochNNNN.ckpt, DIR/sl/sl_losses.csv, and in DIR/ppo the PPO outputs\n"
            "(actor_hybrid_final.ckpt, ppo_log.csv, ppo_episodes.csv, ppo_rewards.png).\n"
            "The options passed on are listed by `vpf train sl --help` and `vpf train ppo --help`.");
  a.add_option("out", "DIR", "run folder (sl/ and ppo/ inside)", "out/hybrid");
  a.add_option("sl-epochs", "N", "supervised epochs before PPO (paper §6: 250)", "250");
  a.add_option("ppo-epochs", "N", "PPO episodes after them (paper §6: 250)", "250");
  std::fputs(a.help_text().c_str(), stdout);
}

}  // namespace

HybridPlan plan_hybrid(int argc, const char* const* argv) {
  std::string out = "out/hybrid", sl_epochs = "250", ppo_epochs = "250";
  std::vector<std::string> sl, ppo;
  const auto& ppo_only = ppo_only_option_names();
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + arg + "'");
    std::string name = arg.substr(2), value;
    bool has_value = false;
    if (const size_t eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_value = true;
    } else if (!is_switch(name)) {
      if (i + 1 >= argc) throw UsageError("option '--" + name + "' needs a value");
      value = argv[++i];
      has_value = true;
    }
    const auto add = [&](std::vector<std::string>& to) {
      to.push_back("--" + name);
      if (has_value) to.push_back(value);
    };
    if (name == "out")
      out = value;
    else if (name == "sl-epochs")
      sl_epochs = value;
    else if (name == "ppo-epochs")
      ppo_epochs = value;
    else if (name == "epochs" || name == "init" || name == "resume" || name == "checkpoint-at")
      throw UsageError("option '--" + name + "' is set by the hybrid command: use --sl-epochs / --ppo-epochs");
    else if (for_both(name)) {
      add(sl);
      add(ppo);
    } else if (std::find(ppo_only.begin(), ppo_only.end(), name) != ppo_only.end())
      add(ppo);
    else
      add(sl);
  }
  int64_t sl_n = 0;
  try {
    sl_n = std::stoll(sl_epochs);
  } catch (const std::exception&) {
    throw UsageError("option '--sl-epochs' expects an integer, got '" + sl_epochs + "'");
  }
  if (sl_n < 1) throw UsageError("option '--sl-epochs' must be >= 1, got '" + sl_epochs + "'");
  HybridPlan plan;
  char name[48];
  std::snprintf(name, sizeof name, "/actor_sl_epoch%04lld.ckpt", static_cast<long long>(sl_n));
  plan.sl_checkpoint = out + "/sl" + name;
  plan.sl_args = {"sl", "--out", out + "/sl", "--epochs", sl_epochs, "--checkpoint-at", sl_epochs};
  plan.sl_args.insert(plan.sl_args.end(), sl.begin(), sl.end());
  plan.ppo_args = {"ppo", "--init", plan.sl_checkpoint, "--out", out + "/ppo", "--epochs", ppo_epochs};
  plan.ppo_args.insert(plan.ppo_args.end(), ppo.begin(), ppo.end());
  return plan;
}

int run_hybrid_command(int argc, const char* const* argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      print_help();
      return kExitOk;
    }
  const HybridPlan plan = plan_hybrid(argc, argv);
  std::fprintf(stderr, "vpf train hybrid: stage 1, supervised learning -> %s\n", plan.sl_checkpoint.c_str());
  const int sl_code = run_with(plan.sl_args, run_sl_command);
  if (sl_code != kExitOk || stop_requested()) return sl_code != kExitOk ? sl_code : kExitError;
  if (!std::filesystem::exists(plan.sl_checkpoint))
    throw InputError("supervised stage left no checkpoint '" + plan.sl_checkpoint + "'");
  std::fprintf(stderr, "vpf train hybrid: stage 2, PPO from %s\n", plan.sl_checkpoint.c_str());
  return run_with(plan.ppo_args, run_ppo_command);
}

}  // namespace vpf::trainer
