#include "task/path_spec.h"

#include <optional>
#include <stdexcept>

#include "pipeline/errors.h"
#include "task/path/builtin_paths.h"
#include "task/path/generated_paths.h"
#include "task/path/path_io.h"
#include "task/path/path_smoothing.h"

namespace vpf::task {
namespace {

std::string where(const std::string& what, const PathOptions& options) {
  return options.context.empty() ? what : what + " " + options.context;
}

Path load_unchecked(const std::string& spec, const PathOptions& options) {
  if (const std::optional<uint64_t> generated = generated_path_seed(spec, 0)) {
    Path path = generated_path(*generated);
    validate_path(path, options.limits, where("path '" + spec + "'", options));
    return path;
  }
  if (is_builtin_path(spec)) {
    Path path = builtin_path(spec);
    if (options.resample_spacing_m > 0) path = resample_path(path, options.resample_spacing_m);
    validate_path(path, options.limits, where("built-in path '" + spec + "'", options));
    return path;
  }
  return options.resample_spacing_m > 0 ? load_path_csv(spec, options.limits, options.resample_spacing_m)
                                        : load_path_csv(spec, options.limits);
}

}  // namespace

bool is_builtin_path(const std::string& spec) {
  for (const auto& name : builtin_path_names())
    if (spec == name) return true;
  return false;
}

std::string resolved_path_spec(const std::string& spec, uint64_t seed) {
  try {
    const std::optional<uint64_t> generated = generated_path_seed(spec, seed);
    return generated ? "generated:" + std::to_string(*generated) : spec;
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

Path load_task_path(const std::string& spec, const PathOptions& options) {
  Path path;
  try {
    path = load_unchecked(spec, options);
    if (options.smoothing_weight > 0) {
      path = smooth_path(path, options.smoothing_weight);
      validate_path(path, options.limits, spec + " (smoothed)");
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(e.what());  // PathError names the file and line already
  }
  return path;
}

Path in_direction(const Path& file_order, int direction) { return direction < 0 ? reversed(file_order) : file_order; }

}  // namespace vpf::task
