#pragma once
// The evaluation figures of the paper from one evaluation's traces: Fig. 8a (TCP
// trajectory over the path, +x and -x), Fig. 8b (error along the path) and Fig. 9 (axis
// power over time), each drawn from the first run in each direction.

#include <string>
#include <vector>

#include "task/path/path.h"
#include "trainer/eval/run_trace.h"

namespace vpf::eval {

struct EvalFigureFiles {  // what was written; empty where no run of that direction exists
  std::string trajectory, error, power_plus_x, power_minus_x;
};

// Writes PREFIX_trajectory.png, PREFIX_error.png, PREFIX_power_+x.png and
// PREFIX_power_-x.png into `out_dir` (which must exist). Along the path, both directions
// are placed by their position measured from the +x start, so the two curves line up.
// Throws std::runtime_error when a file cannot be written.
EvalFigureFiles write_eval_figures(const task::Path& path, const std::vector<RunTrace>& traces,
                                   const std::string& out_dir, const std::string& prefix);

}  // namespace vpf::eval
