#pragma once
// `vpf demo`, stage by stage (paper §4-§7 as separate processes over DDS):
//   1 collect   vpf record + vpf sim --mode expert (training path) -> vpf train sl collects
//   2 sl        the same vpf train sl trains 2N epochs, checkpointing at N (SL-only = 2N)
//   3 ppo       K x vpf sim --mode env + vpf train ppo --init <epoch-N checkpoint> (hybrid)
//   4 eval      vpf eval of both final policies on the test path, both directions
//   5 compare   vpf eval --compare: Table IV with p-values
// Every child writes DIR/logs/NAME.log; a failing stage throws StageError naming the stage
// and that log, after every child has been stopped. DIR ends with recordings/,
// checkpoints/, metrics/, plots/ and report.md (demo_report.h).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "demo/demo_profile.h"
#include "demo/demo_report.h"
#include "pipeline/child_processes.h"
#include "pipeline/errors.h"

namespace vpf::demo {

struct DemoOptions {
  std::string out_dir = "out/demo";
  DemoProfile profile;
  uint32_t domain = 42;
  int threads = 2;                // libtorch threads of vpf train (SL, PPO)
  bool skip_ppo = false;          // the SL half only (no hybrid, no Table IV)
  std::string realism = "ideal";  // --realism of every sim and eval child (vpf sim --realism help)
  std::string bin_dir;            // where the vpf-* executables are
  std::string command_line;       // for the report
};

class StageError : public InputError {
 public:
  using InputError::InputError;
};

class DemoRun {
 public:
  explicit DemoRun(DemoOptions options);
  ~DemoRun();
  // Runs every stage; writes report.md also when a stage fails (then rethrows).
  void run();
  const DemoReport& report() const { return report_; }

 private:
  void preflight();
  void collect_and_train_sl();
  void train_ppo();
  void evaluate();
  void compare();
  void evaluate_extra_cells();  // every policy on profile.extra_cells
  void compare_seeds();         // after every seed: vpf eval --seeds (2 or more seeds)
  // vpf eval --seeds over the arms' files of `cell` ("" = the main one); returns its Markdown.
  std::string seeds_table(const std::string& cell);
  // "" with one seed, else "_seedK": every file of seed K carries it.
  std::string seed_tag() const;

  // Waits for `h` to end, printing its latest progress line (containing `needle`) now and
  // then; throws StageError when it outlives timeout_s or the demo is interrupted.
  void wait_for(ChildProcesses::Handle h, const std::string& needle, double timeout_s);
  ChildProcesses::Handle start(const std::string& name, const std::string& program,
                               const std::vector<std::string>& args, const std::string& stdout_file = "");
  void require_success(ChildProcesses::Handle h);  // exit 0, or StageError with the log
  [[noreturn]] void fail(const std::string& what, ChildProcesses::Handle h = -1);
  void begin_stage(const std::string& name, double expected_s);
  void end_stage(const std::string& detail);
  void progress(const std::string& text);
  double elapsed_s() const;
  std::string path_arg(const std::string& spec) const;  // "smoke" -> the CSV the demo wrote
  std::string dir(const std::string& sub) const { return options_.out_dir + "/" + sub; }

  DemoOptions options_;
  std::unique_ptr<ChildProcesses> children_;
  DemoReport report_;
  double start_s_ = 0, stage_start_s_ = 0, last_progress_s_ = -1e9;
  double expected_after_s_ = 0;  // planned seconds of the stages after this one
  std::string stage_;
  std::string last_progress_text_;
  std::string sl_only_ckpt_, hybrid_start_ckpt_, hybrid_ckpt_;
  std::string sl_only_json_, hybrid_json_;
  int seed_ = 1;  // the training seed being run
  // One eval file per seed and arm, by cell: "" is the main cell, then profile.extra_cells.
  struct ArmFiles {
    std::vector<std::string> sl_only, hybrid, start;
  };
  std::map<std::string, ArmFiles> eval_files_;
};

}  // namespace vpf::demo
