#pragma once
// What an evaluation run is, apart from where it runs (an env over DDS, vpf eval's own
// `vpf sim --mode env` child, or the in-process world of eval_runner.h): the policy's
// signature, the options, one run's trace, and the eval file's content.
//
// A run's numbers (report::EvalRun; end_reason "path_complete", "off_track", "step_limit"):
//   mean_error_mm  mean over every step of the TCP's distance to the path polyline
//                  (Eq. 10, the distance the env's episode tracker reports), in mm;
//   duration_s     the env's episode time (steps x control step in the sim) until the
//                  episode ended; the time to follow the path when completed;
//   completed      the episode ended as END_PATH_COMPLETE;
//   energy_j       the env's episode energy (the sim: sum over steps and axes of
//                  |torque x speed| x control step, Bullet's joint readings).
// Runs alternate +x, -x, +x, ... (half each for an even count, as the paper's 10 runs)
// unless one direction is chosen; run i uses seed + i (camera noise, randomised bench).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim_publisher/env/sim_config.h"
#include "trainer/report/eval_result.h"

namespace vpf::eval {

// The policy: a camera image (resolution_px² x 3 bytes RGB, row 0 at the top; 64 x 64 by
// default) -> the TCP step in metres, in the frame the sim config's actions use
// (camera_frame_actions: x image right, y image up; else workbench x, y). `previous_step_m`
// is the step it returned last in this run (zero at the first step), in the same frame: an
// actor with a direction cue reads it, others ignore it.
using Policy = std::function<Eigen::Vector2d(const uint8_t* rgb, const Eigen::Vector2d& previous_step_m)>;

struct EvalOptions {
  // Robot, heading, action frame, camera, workbench style and image, limits. Its `path`
  // is replaced by `path` below. heading must not be `action` (a Policy gives no turn).
  sim::SimConfig sim;
  std::string path = "test";  // paper §7: the test path; "train" or a CSV file also
  int runs = 10;              // paper §7: 10 runs
  int direction = 0;          // 0: alternate +x / -x; +1 or -1: every run that way
  uint64_t seed = 1;          // run i uses seed + i
  uint32_t max_steps = 0;     // 0: the sim's limit (3 x the path's length / 15 mm, sim_config.h)
  std::string policy_name;    // provenance for the eval file ("expert", a checkpoint)
};

// One run as it happened, for the figures: entry i is after control step i.
struct RunTrace {
  report::EvalRun run;
  std::vector<double> x_m, y_m;                   // measured TCP on the workbench (Fig. 8a)
  std::vector<double> error_mm;                   // distance to the path (Fig. 8b)
  std::vector<double> progress;                   // arc length reached / path length, in [0, 1]
  std::vector<double> time_s;                     // simulated time
  std::vector<std::vector<double>> axis_power_w;  // [axis][step], |torque x speed| (Fig. 9)
};

// Runs -> the eval file's content (policy, path and workbench from the options).
report::EvalResult to_eval_result(const EvalOptions& options, const std::vector<RunTrace>& traces);

// "+x" for direction >= 0, "-x" below.
std::string direction_name(int direction);

// Throws InputError: runs < 1, a direction other than -1, 0, +1, heading `action`.
void check_eval_options(const EvalOptions& options);

}  // namespace vpf::eval
