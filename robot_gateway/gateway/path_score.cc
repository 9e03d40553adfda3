#include "robot_gateway/gateway/path_score.h"

#include <algorithm>

#include "pipeline/errors.h"
#include "sim_publisher/path/builtin_paths.h"
#include "sim_publisher/path/path_io.h"
#include "sim_publisher/path/reward.h"

namespace vpf::gateway {
namespace {
constexpr double kProgressWindowM = 0.05;  // how far along the path one step may advance
constexpr double kEndToleranceM = 0.01;    // within 1 cm of the path's end: complete
}  // namespace

PathScore::PathScore(const sim::Path& path, double off_track_m) : index_(path), off_track_m_(off_track_m) {}

StepScore PathScore::score(const Eigen::Vector2d& tcp_workbench_m) {
  StepScore s;
  s.distance_m = index_.project(tcp_workbench_m).distance_m;  // Eq. 10: nearest point of the polyline
  // Progress follows the path continuously, so a path passing near itself cannot jump ahead.
  arc_length_m_ = index_.project_near(tcp_workbench_m, arc_length_m_, kProgressWindowM).arc_length_m;
  s.progress = arc_length_m_ / index_.length_m();
  s.reward = sim::step_reward(s.distance_m);
  s.complete = arc_length_m_ >= index_.length_m() - kEndToleranceM;
  s.off_track = s.distance_m > off_track_m_;
  return s;
}

sim::PathRelativePose PathScore::relative(const Eigen::Vector2d& tcp_workbench_m, double heading_rad) const {
  return sim::relative_to_path(index_, tcp_workbench_m, heading_rad, arc_length_m_, kProgressWindowM);
}

sim::Path load_gateway_path(const std::string& spec, int direction) {
  sim::Path path;
  try {
    const auto names = sim::builtin_path_names();
    const bool builtin = std::find(names.begin(), names.end(), spec) != names.end();
    path = builtin ? sim::builtin_path(spec) : sim::load_path_csv(spec);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(e.what());  // PathError already names the file and line
  }
  return direction < 0 ? sim::reversed(path) : path;
}

}  // namespace vpf::gateway
