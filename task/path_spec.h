#pragma once
// A path as users name it: a built-in name ("train", "test", "uturn", ...), "generated"
// (a new random path per episode seed) or "generated:S", or a CSV file; then resampled,
// smoothed and validated the same way wherever it is loaded (the sim, the gateway, the
// camera twin, eval's figures), so every component scores the same polyline.

#include <cstdint>
#include <string>

#include "task/path/path.h"
#include "task/path/path_validation.h"

namespace vpf::task {

struct PathOptions {
  double resample_spacing_m = 0;  // > 0: equal arc-length spacing
  double smoothing_weight = 0;    // > 0: CHOLMOD least-squares smoothing (path_smoothing.h)
  PathLimits limits;              // e.g. the robot's reach; default: geometry only
  std::string context;            // appended to messages, e.g. "for robot irb4600"
};

bool is_builtin_path(const std::string& spec);
// "generated" becomes "generated:S" for this seed; other specs name themselves.
// Throws InputError for a malformed "generated:..." spec.
std::string resolved_path_spec(const std::string& spec, uint64_t seed);
// The path in file order (+x). Throws InputError naming the spec (a CSV's file and line).
Path load_task_path(const std::string& spec, const PathOptions& options);
// In travel order: direction -1 reverses it.
Path in_direction(const Path& file_order, int direction);

}  // namespace vpf::task
