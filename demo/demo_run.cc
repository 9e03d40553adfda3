#include "demo/demo_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "pipeline/stop.h"

namespace vpf::demo {
namespace {

namespace fs = std::filesystem;

double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

}  // namespace

DemoRun::DemoRun(DemoOptions options) : options_(std::move(options)) {
  std::error_code error;
  fs::remove_all(dir("logs"), error);  // a rerun into the same folder starts fresh logs
  for (const char* sub : {"logs", "recordings", "checkpoints", "metrics", "plots", "work"}) {
    fs::create_directories(dir(sub), error);
    if (error) throw InputError("--out: cannot create '" + dir(sub) + "': " + error.message());
  }
  children_ = std::make_unique<ChildProcesses>(options_.bin_dir, dir("logs"));
  report_.command_line = options_.command_line;
  report_.out_dir = options_.out_dir;
  report_.domain = options_.domain;
}

DemoRun::~DemoRun() = default;

double DemoRun::elapsed_s() const { return now_s() - start_s_; }

std::string DemoRun::path_arg(const std::string& spec) const {
  return spec == "smoke" ? dir("work/smoke_path.csv") : spec;
}

void DemoRun::run() {
  start_s_ = now_s();
  const DemoProfile& p = options_.profile;
  std::printf("vpf demo: profile %s, DDS domain %u, output in %s\n%s", p.name.c_str(), options_.domain,
              options_.out_dir.c_str(), budgets_text(p).c_str());
  std::fflush(stdout);
  try {
    preflight();
    // Each training seed runs the whole protocol; the arms are then compared across seeds.
    for (seed_ = p.first_seed; seed_ < p.first_seed + p.seeds; ++seed_) {
      if (p.seeds > 1) std::printf("vpf demo: training seed %d (%d of %d)\n", seed_, seed_ - p.first_seed + 1, p.seeds);
      collect_and_train_sl();
      if (options_.skip_ppo) {
        report_.stages.push_back({"ppo", p.ppo_s, 0, "skipped", "--skip-ppo: no hybrid policy"});
      } else {
        train_ppo();
      }
      evaluate();
      if (!options_.skip_ppo) compare();
    }
    if (p.seeds > 1) compare_seeds();
  } catch (const std::exception& e) {
    children_->stop_all(5.0);
    if (!report_.stages.empty() && report_.stages.back().status == "running") {
      report_.stages.back().status = "failed";
      report_.stages.back().wall_s = now_s() - stage_start_s_;
    }
    report_.failure = e.what();
    report_.total_s = elapsed_s();
    try {
      write_report_md(report_, p, dir("report.md"));
    } catch (const std::exception&) {
    }
    throw;
  }
  report_.total_s = elapsed_s();
  write_report_md(report_, p, dir("report.md"));
  std::printf("vpf demo: done in %s; report %s\n", duration_text(report_.total_s).c_str(), dir("report.md").c_str());
}

void DemoRun::begin_stage(const std::string& name, double expected_s) {
  stage_ = name;
  stage_start_s_ = now_s();
  last_progress_text_.clear();
  const DemoProfile& p = options_.profile;
  report_.stages.push_back(
      {p.seeds > 1 ? name + " (seed " + std::to_string(seed_) + ")" : name, expected_s, 0, "running", ""});
  double remaining = 0;  // this stage and the ones after it, as planned
  expected_after_s_ = 0;
  bool after = false;
  const double ppo_s = options_.skip_ppo ? 0 : p.ppo_s;
  const double cells_s = p.eval_s * static_cast<double>(p.extra_cells.size());
  for (const auto& [stage, s] : std::vector<std::pair<std::string, double>>{{"preflight", 2.0},
                                                                            {"collect", p.collect_s},
                                                                            {"sl", p.sl_s},
                                                                            {"ppo", ppo_s},
                                                                            {"eval", p.eval_s},
                                                                            {"eval-cells", cells_s}}) {
    if (after) expected_after_s_ += s;
    after = after || stage == name;
    if (after) remaining += s;
  }
  // The seeds still to come after this one.
  const double later_seeds_s =
      std::max(0, p.first_seed + p.seeds - 1 - seed_) * (p.collect_s + p.sl_s + ppo_s + p.eval_s + cells_s);
  expected_after_s_ += later_seeds_s;
  remaining += later_seeds_s;
  std::printf("vpf demo [%s] stage %s (expected ~%s, demo ETA ~%s)\n", duration_text(elapsed_s()).c_str(), name.c_str(),
              duration_text(expected_s).c_str(), duration_text(remaining).c_str());
  std::fflush(stdout);
}

void DemoRun::end_stage(const std::string& detail) {
  StageTime& stage = report_.stages.back();
  stage.wall_s = now_s() - stage_start_s_;
  stage.status = "ok";
  stage.detail = detail;
  std::printf("vpf demo [%s] stage %s done in %s: %s\n", duration_text(elapsed_s()).c_str(), stage_.c_str(),
              duration_text(stage.wall_s).c_str(), detail.c_str());
  std::fflush(stdout);
}

void DemoRun::progress(const std::string& text) {
  // "$ ..." is the command line the log starts with, not progress.
  const std::string line = text.rfind("$ ", 0) == 0 ? "" : text;
  // A new line from the child at most every 10 s, the same one again after 30 s: long
  // stages show life without flooding.
  const double since = now_s() - last_progress_s_;
  if (since < 10 || (line == last_progress_text_ && since < 30)) return;
  last_progress_s_ = now_s();
  last_progress_text_ = line;
  const double in_stage = now_s() - stage_start_s_;
  // The child's own ETA where it prints one (vpf train, vpf eval), else the plan.
  const double child_eta = eta_in_line_s(line);
  const double eta =
      (child_eta >= 0 ? child_eta : std::max(0.0, report_.stages.back().expected_s - in_stage)) + expected_after_s_;
  std::printf("vpf demo [%s] %s (%s in stage, demo ETA ~%s): %s\n", duration_text(elapsed_s()).c_str(), stage_.c_str(),
              duration_text(in_stage).c_str(), duration_text(eta).c_str(), line.empty() ? "running" : line.c_str());
  std::fflush(stdout);
}

void DemoRun::fail(const std::string& what, ChildProcesses::Handle h) {
  std::string message = "stage " + stage_ + ": " + what;
  if (h >= 0) {
    message += " (log " + children_->log_file(h) + ")";
    const std::string last = last_line_of(children_->log_file(h));
    if (!last.empty() && last[0] != '$') message += ": " + last;
  }
  throw StageError(message);
}

void DemoRun::wait_for(ChildProcesses::Handle h, const std::string& needle, double timeout_s) {
  const double start = now_s();
  while (children_->running(h)) {
    if (stop_requested()) fail("interrupted (SIGINT/SIGTERM); every child process was stopped");
    if (now_s() - start > timeout_s)
      fail(children_->name(h) + " still running after " + duration_text(timeout_s) + " (limit); stopped", h);
    progress(last_line_of(children_->log_file(h), needle));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

void DemoRun::require_success(ChildProcesses::Handle h) {
  const int code = children_->exit_code(h);
  if (code != 0) fail(children_->name(h) + " exited with status " + std::to_string(code), h);
}

}  // namespace vpf::demo
