#include "trainer/eval/run_trace.h"

#include <filesystem>
#include <fstream>

#include "pipeline/errors.h"

namespace vpf::eval {

void check_eval_options(const EvalOptions& options) {
  if (options.runs < 1) throw InputError("eval: --runs must be at least 1, got " + std::to_string(options.runs));
  if (options.direction < -1 || options.direction > 1)
    throw InputError("eval: direction must be +1 (+x), -1 (-x) or 0 (both)");
  if (options.sim.heading == sim::HeadingMode::action)
    throw InputError("eval: --heading action needs a policy that turns the camera; use follow or fixed");
  // The sim decodes the image at its first episode; a typo fails here, before any run.
  if (options.sim.workbench_image) {
    const std::string& file = options.sim.workbench_image->file;
    if (!std::filesystem::exists(file)) throw InputError("eval: --workbench-image: '" + file + "' does not exist");
    if (!std::ifstream(file)) throw InputError("eval: --workbench-image: cannot read '" + file + "'");
  }
}

std::string direction_name(int direction) { return direction < 0 ? "-x" : "+x"; }

report::EvalResult to_eval_result(const EvalOptions& options, const std::vector<RunTrace>& traces) {
  report::EvalResult result;
  result.policy = options.policy_name;
  result.path = options.path;
  result.workbench = options.sim.workbench_image ? options.sim.workbench_image->file : "";
  for (const RunTrace& trace : traces) result.runs.push_back(trace.run);
  return result;
}

}  // namespace vpf::eval
