#pragma once
// The outcome of evaluating one policy closed loop (paper §7): one record per run and
// the summary over the runs, as `vpf eval` writes it to JSON and `vpf eval --compare`
// reads it back. Plain data, no simulation here (trainer/eval/ produces it).

#include <cstdint>
#include <string>
#include <vector>

#include "trainer/report/summary_stats.h"

namespace vpf::report {

struct EvalRun {
  std::string direction = "+x";  // "+x": path in file order; "-x": reversed
  double mean_error_mm = 0;      // mean over every step of the TCP's distance to the path (Eq. 10)
  double duration_s = 0;         // simulated time until the path's end (or until the run stopped)
  bool completed = false;        // reached the path's end (not off track, not out of steps)
  double energy_j = 0;           // sum over steps and axes of |torque x speed| x dt
  // Provenance, optional in files: written when known, 0 / empty when read from files
  // without them.
  uint64_t seed = 0;
  uint32_t steps = 0;
  std::string end_reason;  // "path_complete", "off_track", "step_limit", ...
};

// Which runs each summary covers [ours: the paper's runs all complete, so it need not say]:
//  - error_mm over every run: a policy that leaves the path is still judged on how far
//    it was from it while it ran (its failure shows in completion_rate);
//  - duration_s and energy_j over completed runs only: "time (energy) to follow the path"
//    has no value for a run that never reached the end, and a run that left early would
//    look fast and cheap.
struct EvalSummary {
  Summary error_mm, duration_s, energy_j;
  double completion_rate = 0;  // completed runs / runs, in [0, 1]; NaN with no runs
};

struct EvalResult {
  std::string policy;          // what was evaluated: a checkpoint file, "expert", ...
  std::string path;            // "test", "train" or the CSV file
  std::string workbench;       // the workbench image, empty for the drawn bench
  std::string realism;         // the cell evaluated in (vpf sim --realism; optional in files)
  std::string policy_realism;  // the cell the policy learnt in (optional in files)
  // Where the runs ran [ours, optional in files]: "in-process" (vpf eval's own simulation) or
  // "env K on DDS domain D" (vpf eval --drive-env: a vpf sim --mode env or the robot gateway).
  std::string env;
  // Per-step policy inference wall time over every run (optional in files; n = 0: not measured).
  struct Latency {
    double p50_ms = 0, p99_ms = 0, max_ms = 0;
    uint64_t n = 0;
  } inference;
  // Per-step wait for the env [ours, optional in files]: from an action sent to the env's
  // answer taken (the next observation, or the last step's result): the env's step and
  // render, or the robot's move, plus the transport. n = 0: not measured.
  Latency env_step;
  std::vector<EvalRun> runs;
};

// p50 / p99 (R type 7, as the summaries) and max of per-step times in ms.
EvalResult::Latency latency_of(const std::vector<double>& times_ms);

EvalSummary summarise(const EvalResult& result);

// The samples the summaries and the significance tests use (selection as above).
std::vector<double> error_samples_mm(const EvalResult& result);
std::vector<double> duration_samples_s(const EvalResult& result);
std::vector<double> energy_samples_j(const EvalResult& result);

}  // namespace vpf::report
