// The stages of DemoRun (demo_run.h), in the order they run.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "demo/demo_run.h"
#include "pipeline/stop.h"
#include "trainer/report/csv_plot.h"
#include "trainer/report/figures.h"

namespace vpf::demo {
namespace {

namespace fs = std::filesystem;

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void move_into(const std::string& from, const std::string& to) {
  std::error_code error;
  fs::rename(from, to, error);
  if (error) throw StageError("cannot move '" + from + "' to '" + to + "': " + error.message());
}

std::string checkpoint_file(const std::string& dir, int64_t epoch) {
  char name[48];
  std::snprintf(name, sizeof name, "/actor_sl_epoch%04lld.ckpt", static_cast<long long>(epoch));
  return dir + name;
}

// "vpf train sl summary: 58 pairs, ..., loss CSV work/..." -> "58 pairs, ...": the files it
// names were moved into checkpoints/ and metrics/.
std::string summary_before(const std::string& line, const std::string& cut) {
  const size_t colon = line.find("summary: ");
  std::string text = colon == std::string::npos ? line : line.substr(colon + 9);
  return text.substr(0, text.find(cut));
}

void write_smoke_path(const std::string& file) {
  std::ofstream out(file);
  out << "x_m,y_m\n# vpf demo --profile smoke: a gentle S-curve, 30 waypoints 1.5 cm apart\n";
  for (int i = 0; i < 30; ++i) {
    const double x = -0.2 + 0.015 * i;
    out << x << "," << 0.03 * std::sin(8.0 * x) << "\n";
  }
  if (!out.flush()) throw StageError("cannot write '" + file + "'");
}

}  // namespace

ChildProcesses::Handle DemoRun::start(const std::string& name, const std::string& program,
                                      const std::vector<std::string>& args, const std::string& stdout_file) {
  const ChildProcesses::Handle h = children_->start(name, program, args, stdout_file);
  report_.commands.push_back(children_->command_line(h) + "    # log: logs/" + name + ".log");
  return h;
}

void DemoRun::preflight() {
  begin_stage("preflight", 2);
  for (const char* program : {"vpf-sim", "vpf-record", "vpf-train", "vpf-eval"})
    if (!fs::exists(options_.bin_dir + "/" + program))
      fail(std::string(program) + " is not built in " + options_.bin_dir);
  if (!options_.skip_ppo) {
    // The PPO trainer is asked now, not after the SL stage's minutes.
    const auto h = children_->start("preflight_ppo", "vpf-train", {"ppo", "--help"});
    wait_for(h, "\n", 60);  // no progress lines: the help text is not one
    if (children_->exit_code(h) != 0)
      fail("this build's vpf train has no 'ppo' mode (vpf train ppo --help failed, log " + children_->log_file(h) +
           "); give --skip-ppo to run the SL half only");
    if (!options_.profile.ppo_extra_args.empty()) {
      // The extra options, checked now: usage errors exit 2 before the (missing) checkpoint
      // is read, which exits 1.
      std::vector<std::string> check = {"ppo", "--init", dir("work/preflight.ckpt"), "--out", dir("work/preflight")};
      check.insert(check.end(), options_.profile.ppo_extra_args.begin(), options_.profile.ppo_extra_args.end());
      const auto c = children_->start("preflight_ppo_args", "vpf-train", check);
      wait_for(c, "\n", 60);
      if (children_->exit_code(c) == 2)
        fail("vpf train ppo refuses the PPO options (--ppo-args): " + last_line_of(children_->log_file(c), "error"), c);
    }
  }
  const DemoProfile& p = options_.profile;
  const bool smoke_cell =
      std::any_of(p.extra_cells.begin(), p.extra_cells.end(), [](const auto& cell) { return cell.path == "smoke"; });
  if (p.train_path == "smoke" || p.eval_path == "smoke" || smoke_cell) write_smoke_path(path_arg("smoke"));
  end_stage("executables in " + options_.bin_dir);
}

void DemoRun::collect_and_train_sl() {
  const DemoProfile& p = options_.profile;
  const std::string d = std::to_string(options_.domain);
  const std::string sl_dir = dir("work/sl");
  std::error_code error;
  const std::string tag = seed_tag(), seed = std::to_string(seed_);
  const std::string recording = "recordings/collect" + tag + ".mcap";
  fs::remove(dir(recording), error);
  fs::create_directories(sl_dir, error);

  begin_stage("collect", p.collect_s);
  // Recorder and trainer subscribe first; the expert waits for both observation readers
  // (--wait-subscribers 2), so neither misses the first frames.
  const auto recorder = start("record" + tag, "vpf-record", {"-o", dir(recording), "--domain", d});
  std::vector<std::string> train_args = {"sl",
                                         "--domain",
                                         d,
                                         "--episodes",
                                         std::to_string(p.collect_episodes),
                                         "--epochs",
                                         std::to_string(2 * p.sl_half_epochs),
                                         "--checkpoint-at",
                                         std::to_string(p.sl_half_epochs),
                                         "--threads",
                                         std::to_string(options_.threads),
                                         "--out",
                                         sl_dir,
                                         "--wait-timeout",
                                         "120",
                                         "--realism",
                                         options_.realism,
                                         "--seed",
                                         seed,
                                         "--precision",
                                         p.precision};
  if (p.max_samples) train_args.insert(train_args.end(), {"--samples", std::to_string(p.max_samples)});
  train_args.insert(train_args.end(), p.sl_extra_args.begin(), p.sl_extra_args.end());
  const auto trainer = start("train_sl" + tag, "vpf-train", train_args);
  std::vector<std::string> expert_args = {"--mode",
                                          "expert",
                                          "--path",
                                          path_arg(p.train_path),
                                          "--episodes",
                                          std::to_string(p.collect_episodes),
                                          "--direction",
                                          "both",
                                          "--domain",
                                          d,
                                          "--wait-subscribers",
                                          "2",
                                          "--wait-timeout",
                                          "120",
                                          "--realism",
                                          options_.realism,
                                          "--seed",
                                          seed};
  expert_args.insert(expert_args.end(), p.collect_sim_args.begin(), p.collect_sim_args.end());
  expert_args.insert(expert_args.end(), p.collect_extra_args.begin(), p.collect_extra_args.end());
  expert_args.insert(expert_args.end(), p.camera_args.begin(), p.camera_args.end());
  const auto sim = start("sim_expert" + tag, "vpf-sim", expert_args);
  wait_for(sim, "", 600 + 4 * p.collect_s);
  require_success(sim);
  // Collection is over when the trainer says so; the recorder has had the same samples.
  const std::string log = children_->log_file(trainer);
  const auto collected_at = std::chrono::steady_clock::now();
  while (last_line_of(log, "collected ").empty()) {
    if (!children_->running(trainer)) {
      require_success(trainer);
      fail("vpf train sl ended without collecting", trainer);
    }
    if (stop_requested()) fail("interrupted (SIGINT/SIGTERM); every child process was stopped");
    if (std::chrono::steady_clock::now() - collected_at > std::chrono::seconds(180))
      fail("vpf train sl did not finish collecting within 180 s of the expert's end", trainer);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  if (children_->stop(recorder, 20.0) != 0) fail("vpf record did not stop cleanly", recorder);
  const std::string collected = last_line_of(log, "collected ");
  end_stage(collected.substr(collected.find("collected")));

  begin_stage("sl", p.sl_s);
  wait_for(trainer, "epoch ", 3600 + 6 * p.sl_s);
  require_success(trainer);
  sl_only_ckpt_ = dir("checkpoints/" + sl_only_name(p) + tag + "_final.ckpt");
  hybrid_start_ckpt_ = dir("checkpoints/sl" + std::to_string(p.sl_half_epochs) + tag + "_hybrid_start.ckpt");
  move_into(checkpoint_file(sl_dir, 2 * p.sl_half_epochs), sl_only_ckpt_);
  move_into(checkpoint_file(sl_dir, p.sl_half_epochs), hybrid_start_ckpt_);
  const std::string losses_csv = "metrics/sl_losses" + tag + ".csv";
  move_into(sl_dir + "/sl_losses.csv", dir(losses_csv));
  const report::CsvColumns losses = report::read_csv_columns(dir(losses_csv));
  report::plot_loss_curves(losses.column("train_loss", losses_csv), losses.column("test_loss", losses_csv),
                           dir("plots/fig6a_sl_loss" + tag + ".png"));
  report_.files.push_back({recording, "every vpf topic during collection (vpf bag info, vpf replay)"});
  report_.files.push_back(
      {"checkpoints/" + fs::path(sl_only_ckpt_).filename().string(), "SL-only policy (" + sl_only_label(p) + ")"});
  report_.files.push_back({"checkpoints/" + fs::path(hybrid_start_ckpt_).filename().string(),
                           "the same SL run at epoch " + std::to_string(p.sl_half_epochs) + ": where PPO starts"});
  report_.files.push_back({losses_csv, "SL train/test loss per epoch"});
  report_.files.push_back({"plots/fig6a_sl_loss" + tag + ".png", "Fig. 6a: SL loss curves"});
  end_stage(summary_before(last_line_of(log, "summary:"), ", loss CSV"));
}

void DemoRun::train_ppo() {
  const DemoProfile& p = options_.profile;
  const std::string d = std::to_string(options_.domain);
  const std::string ppo_dir = dir("work/ppo");
  std::error_code error;
  fs::create_directories(ppo_dir, error);
  begin_stage("ppo", p.ppo_s);
  std::vector<ChildProcesses::Handle> sims;
  std::string env_ids;
  for (int k = 0; k < p.env_count; ++k) {
    std::vector<std::string> env_args = {"--mode",
                                         "env",
                                         "--env-id",
                                         std::to_string(k),
                                         "--path",
                                         path_arg(p.ppo_path),
                                         "--domain",
                                         d,
                                         "--quiet",
                                         "--realism",
                                         options_.realism,
                                         "--seed",
                                         std::to_string(1000 * seed_ + k)};
    env_args.insert(env_args.end(), p.env_sim_args.begin(), p.env_sim_args.end());
    env_args.insert(env_args.end(), p.camera_args.begin(), p.camera_args.end());
    sims.push_back(start("sim_env" + std::to_string(k) + seed_tag(), "vpf-sim", env_args));
    env_ids += (k ? "," : "") + std::to_string(k);
  }
  std::vector<std::string> args = {"ppo",
                                   "--init",
                                   hybrid_start_ckpt_,
                                   "--out",
                                   ppo_dir,
                                   "--env-ids",
                                   env_ids,
                                   "--epochs",
                                   std::to_string(p.ppo_epochs),
                                   "--path",
                                   path_arg(p.ppo_path),
                                   "--domain",
                                   d,
                                   "--realism",
                                   options_.realism,
                                   "--seed",
                                   std::to_string(seed_),
                                   "--threads",
                                   std::to_string(options_.threads),
                                   "--precision",
                                   p.precision};
  args.insert(args.end(), p.ppo_extra_args.begin(), p.ppo_extra_args.end());
  const auto trainer = start("train_ppo" + seed_tag(), "vpf-train", args);
  wait_for(trainer, "", 3600 + 6 * p.ppo_s);
  for (const auto sim : sims)
    if (!children_->running(sim) && children_->exit_code(sim) != 0)
      fail("vpf sim --mode env ended with status " + std::to_string(children_->exit_code(sim)), sim);
  require_success(trainer);
  for (const auto sim : sims) children_->stop(sim, 10.0);

  const std::string tag = seed_tag();
  hybrid_ckpt_ = dir("checkpoints/" + hybrid_name(p) + tag + "_final.ckpt");
  move_into(ppo_dir + "/actor_hybrid_final.ckpt", hybrid_ckpt_);
  for (const std::string csv : {"ppo_log", "ppo_episodes"})
    if (fs::exists(ppo_dir + "/" + csv + ".csv")) {
      const std::string name = "metrics/" + csv + tag + ".csv";
      move_into(ppo_dir + "/" + csv + ".csv", dir(name));
      report_.files.push_back({name, csv == "ppo_log" ? "PPO log of vpf train ppo, per update, with diagnostics"
                                                      : "PPO log of vpf train ppo, per episode"});
    }
  for (const auto& entry : fs::directory_iterator(ppo_dir))
    if (entry.path().extension() == ".png") {
      const std::string stem = entry.path().stem().string();
      const bool rewards = stem == "ppo_rewards";
      const std::string name = (rewards ? "plots/fig6b_" : "plots/") + stem + tag + ".png";
      move_into(entry.path().string(), dir(name));
      report_.files.push_back({name, rewards ? "Fig. 6b: PPO return per episode and its 100-episode average"
                                             : "PPO diagnostics per update (README: reading PPO's diagnostics)"});
    }
  report_.files.push_back({"work/ppo/", "vpf train ppo's intermediate checkpoints"});
  report_.files.push_back(
      {"checkpoints/" + fs::path(hybrid_ckpt_).filename().string(), "hybrid policy (" + hybrid_label(p) + ")"});
  end_stage(summary_before(last_line_of(children_->log_file(trainer), "summary:"), ", log "));
}

void DemoRun::evaluate() {
  const DemoProfile& p = options_.profile;
  begin_stage("eval", p.eval_s);
  struct Job {
    std::string name, label, checkpoint, json;
    ChildProcesses::Handle h = -1;
  };
  const std::string tag = seed_tag();
  std::vector<Job> jobs = {{sl_only_name(p) + tag, sl_only_label(p), sl_only_ckpt_, ""}};
  if (!options_.skip_ppo) jobs.push_back({hybrid_name(p) + tag, hybrid_label(p), hybrid_ckpt_, ""});
  // For reference, not in Table IV: the hybrid's SL start, so the report shows what PPO added.
  const std::string start_name = "sl" + std::to_string(p.sl_half_epochs) + tag + "_hybrid_start";
  jobs.push_back({start_name, "SL-" + std::to_string(p.sl_half_epochs) + " (hybrid start)", hybrid_start_ckpt_, ""});
  // Both at once, one inference thread each: two cores, two independent simulations.
  for (Job& job : jobs) {
    job.json = dir("metrics/eval_" + job.name + ".json");
    std::vector<std::string> args = {"--policy",       job.checkpoint,
                                     "--path",         path_arg(p.eval_path),
                                     "--runs",         std::to_string(p.eval_runs),
                                     "--direction",    "both",
                                     "--json",         job.json,
                                     "--plots",        dir("plots"),
                                     "--plots-prefix", "fig8_9_" + job.name,
                                     "--threads",      "1",
                                     "--realism",      options_.realism,
                                     "--domain",       std::to_string(options_.domain)};  // its own sim's
    args.insert(args.end(), p.camera_args.begin(), p.camera_args.end());
    job.h = start("eval_" + job.name, "vpf-eval", args, dir("metrics/eval_" + job.name + "_summary.txt"));
  }
  for (Job& job : jobs) {
    wait_for(job.h, "run ", 1800 + 6 * p.eval_s);
    require_success(job.h);
    report_.eval_summaries.push_back(read_text(dir("metrics/eval_" + job.name + "_summary.txt")));
    std::fputs(report_.eval_summaries.back().c_str(), stdout);
    report_.files.push_back({"metrics/eval_" + job.name + ".json", job.label + ": per-run errors, durations, energy"});
    report_.files.push_back({"plots/fig8_9_" + job.name + "_trajectory.png", "Fig. 8a: " + job.label + " TCP vs path"});
    report_.files.push_back(
        {"plots/fig8_9_" + job.name + "_error.png", "Fig. 8b: " + job.label + " error along the path"});
    report_.files.push_back({"plots/fig8_9_" + job.name + "_power_+x.png / _power_-x.png",
                             "Fig. 9: " + job.label + " axis power over time"});
  }
  ArmFiles& files = eval_files_[""];
  sl_only_json_ = jobs[0].json;
  files.sl_only.push_back(sl_only_json_);
  files.start.push_back(jobs.back().json);
  if (!options_.skip_ppo) {
    hybrid_json_ = jobs[1].json;
    files.hybrid.push_back(hybrid_json_);
  }
  end_stage(std::to_string(jobs.size()) + " policies x " + std::to_string(p.eval_runs) + " runs on " + p.eval_path);
  if (!p.extra_cells.empty()) evaluate_extra_cells();
}

void DemoRun::evaluate_extra_cells() {
  const DemoProfile& p = options_.profile;
  begin_stage("eval-cells", p.eval_s * static_cast<double>(p.extra_cells.size()));
  struct Job {
    std::string cell, json;
    std::vector<std::string>* files;
    ChildProcesses::Handle h = -1;
  };
  const std::string tag = seed_tag();
  std::vector<Job> jobs;
  for (const DemoProfile::EvalCell& cell : p.extra_cells) {
    const auto add = [&](const std::string& name, const std::string& checkpoint, std::vector<std::string>& files) {
      Job job{cell.name, dir("metrics/eval_" + name + "__" + cell.name + ".json"), &files};
      std::vector<std::string> args = {"--policy",    checkpoint,
                                       "--path",      path_arg(cell.path),
                                       "--runs",      std::to_string(p.eval_runs),
                                       "--direction", "both",
                                       "--json",      job.json,
                                       "--threads",   "1",
                                       "--realism",   options_.realism,
                                       "--domain",    std::to_string(options_.domain)};
      args.insert(args.end(), cell.sim_args.begin(), cell.sim_args.end());
      args.insert(args.end(), p.camera_args.begin(), p.camera_args.end());
      job.h = start("eval_" + name + "__" + cell.name, "vpf-eval", args);
      jobs.push_back(job);
    };
    // The names of the main cell's files, then "__CELL".
    ArmFiles& files = eval_files_[cell.name];
    add(sl_only_name(p) + tag, sl_only_ckpt_, files.sl_only);
    if (!options_.skip_ppo) add(hybrid_name(p) + tag, hybrid_ckpt_, files.hybrid);
    add("sl" + std::to_string(p.sl_half_epochs) + tag + "_hybrid_start", hybrid_start_ckpt_, files.start);
    // One cell's policies at a time (each eval is one thread: two cores).
    for (Job& job : jobs) {
      wait_for(job.h, "run ", 1800 + 6 * p.eval_s);
      require_success(job.h);
      job.files->push_back(job.json);
    }
    jobs.clear();
  }
  report_.files.push_back({"metrics/eval_*__CELL.json",
                           "every policy on the extra evaluation cells (paths and "
                           "workbenches no training used)"});
  end_stage(std::to_string(p.extra_cells.size()) + " more cells x " + std::to_string(p.eval_runs) + " runs");
}

void DemoRun::compare() {
  const DemoProfile& p = options_.profile;
  begin_stage("compare", 1);
  const std::string table_file = dir("metrics/table_iv" + seed_tag() + ".txt");
  const auto h = start("compare" + seed_tag(), "vpf-eval",
                       {"--compare", sl_only_json_, hybrid_json_, "--names", sl_only_label(p) + "," + hybrid_label(p)},
                       table_file);
  wait_for(h, "", 120);
  require_success(h);
  const std::string table = read_text(table_file);
  if (p.seeds > 1) report_.table_iv += "Seed " + std::to_string(seed_) + ":\n";
  report_.table_iv += table;
  std::printf("\nTable IV (%s, seed %d, %d runs each on %s):\n%s\n", p.name.c_str(), seed_, p.eval_runs,
              p.eval_path.c_str(), table.c_str());
  const std::string name = "metrics/table_iv" + seed_tag() + ".txt";
  report_.files.push_back({name, "Table IV: SL-only against hybrid, with p-values (runs of one seed)"});
  end_stage("Table IV in " + name);
}

std::string DemoRun::seed_tag() const {
  const DemoProfile& p = options_.profile;
  return p.seeds > 1 || p.first_seed != 1 ? "_seed" + std::to_string(seed_) : "";
}

std::string DemoRun::seeds_table(const std::string& cell) {
  const DemoProfile& p = options_.profile;
  const ArmFiles& arms = eval_files_[cell];
  const auto files = [](const std::vector<std::string>& jsons) {
    std::string list;
    for (const std::string& f : jsons) list += (list.empty() ? "" : ",") + f;
    return list;
  };
  const std::string stem = cell.empty() ? "metrics/seeds_table" : "metrics/seeds_table__" + cell;
  std::vector<std::string> args = {
      "--seeds",         "--baseline", sl_only_label(p),    "--markdown",
      dir(stem + ".md"), "--json",     dir(stem + ".json"), sl_only_label(p) + "=" + files(arms.sl_only)};
  if (!options_.skip_ppo) args.push_back(hybrid_label(p) + "=" + files(arms.hybrid));
  // The hybrid's own SL start as a third arm: what PPO added, beside what SL's second half added.
  args.push_back("SL-" + std::to_string(p.sl_half_epochs) + " (start)=" + files(arms.start));
  const auto h = start(cell.empty() ? "seeds" : "seeds__" + cell, "vpf-eval", args, dir(stem + ".txt"));
  wait_for(h, "", 120);
  require_success(h);
  report_.files.push_back({stem + ".md", "arms across training seeds (mean ± 95 % CI)" +
                                             (cell.empty() ? std::string() : " on cell " + cell)});
  report_.files.push_back({stem + ".json", "the same, as JSON"});
  return read_text(dir(stem + ".md"));
}

void DemoRun::compare_seeds() {
  const DemoProfile& p = options_.profile;
  begin_stage("seeds", 1);
  report_.seeds_table = seeds_table("");
  std::printf("\nAcross %d training seeds (%s, %d runs per seed on %s):\n%s\n", p.seeds, p.name.c_str(), p.eval_runs,
              p.eval_path.c_str(), report_.seeds_table.c_str());
  for (const DemoProfile::EvalCell& cell : p.extra_cells) {
    const std::string table = seeds_table(cell.name);
    report_.seeds_table += "\n#### Cell " + cell.name + " (path " + cell.path +
                           (cell.sim_args.empty() ? ", drawn workbench" : ", randomised workbench, camera noise SD 8") +
                           ")\n\n" + table;
    std::printf("\nCell %s:\n%s\n", cell.name.c_str(), table.c_str());
  }
  end_stage("across-seeds tables in metrics/seeds_table*.md");
}

}  // namespace vpf::demo
