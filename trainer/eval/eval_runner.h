#pragma once
// Closed-loop evaluation of a policy in the simulation (paper §7): per run, the TCP starts
// at the path's first waypoint and every control step is observe() -> policy -> apply(),
// until the episode ends (path complete, off track, or the step limit). No exploration
// noise here: the policy is evaluated as given. One SimWorld in process, no DDS.
//
// `vpf eval` itself runs in a `vpf sim --mode env` child over DDS (trainer/policy/), so the
// trainer links no simulation code; this in-process loop is the baseline the eval benchmark
// measures it against, and what unit tests of the statistics run. Run numbers: run_trace.h.

#include <cstdint>
#include <memory>
#include <vector>

#include "trainer/eval/run_trace.h"

namespace vpf::sim {
class SimWorld;
}

namespace vpf::eval {

class EvalRunner {
 public:
  // Builds the world and checks the input before any run: a bad path or URDF, a missing
  // or unreadable workbench image, heading `action`, runs < 1 or a direction other than
  // -1, 0, +1 throw vpf::InputError with a message naming the file or option.
  explicit EvalRunner(const EvalOptions& options);
  ~EvalRunner();

  // One episode to its end. A policy returning a non-finite step throws InputError
  // naming the step.
  RunTrace run_one(const Policy& policy, int direction, uint64_t seed);
  // options.runs runs, directions and seeds as described above.
  std::vector<RunTrace> run_all(const Policy& policy);

  // The world, e.g. for an oracle policy that asks the sim for the expert's step.
  const sim::SimWorld& world() const { return *world_; }
  const EvalOptions& options() const { return options_; }

 private:
  EvalOptions options_;
  std::unique_ptr<sim::SimWorld> world_;
};

}  // namespace vpf::eval
