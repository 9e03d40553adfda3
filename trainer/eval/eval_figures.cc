#include "trainer/eval/eval_figures.h"

#include "trainer/report/figures.h"

namespace vpf::eval {
namespace {

const RunTrace* first_run(const std::vector<RunTrace>& traces, const std::string& direction) {
  for (const RunTrace& t : traces)
    if (t.run.direction == direction) return &t;
  return nullptr;
}

report::Curve trajectory_of(const RunTrace* trace) {
  return trace ? report::Curve{trace->x_m, trace->y_m} : report::Curve{};
}

// Error against the position along the path from the +x start, in % of its length.
report::Curve error_along(const RunTrace* trace) {
  report::Curve curve;
  if (!trace) return curve;
  const bool reversed = trace->run.direction == "-x";
  for (std::size_t i = 0; i < trace->error_mm.size(); ++i) {
    curve.x.push_back(100.0 * (reversed ? 1.0 - trace->progress[i] : trace->progress[i]));
    curve.y.push_back(trace->error_mm[i]);
  }
  return curve;
}

}  // namespace

EvalFigureFiles write_eval_figures(const task::Path& path, const std::vector<RunTrace>& traces,
                                   const std::string& out_dir, const std::string& prefix) {
  const RunTrace* plus = first_run(traces, "+x");
  const RunTrace* minus = first_run(traces, "-x");
  const std::string base = out_dir + "/" + prefix + "_";
  EvalFigureFiles files;

  report::Curve path_curve;
  for (const auto& p : path.waypoints_m) {
    path_curve.x.push_back(p.x());
    path_curve.y.push_back(p.y());
  }
  files.trajectory = base + "trajectory.png";
  report::plot_trajectories(path_curve, trajectory_of(plus), trajectory_of(minus), files.trajectory);
  files.error = base + "error.png";
  report::plot_error_along_path(error_along(plus), error_along(minus), "position along the path from the +x start (%)",
                                files.error);
  // Fig. 9 needs a power value per step: an env that does not report them (the gateway) gets none.
  const auto has_power = [](const RunTrace* t) {
    return t && !t->axis_power_w.empty() && !t->time_s.empty() && t->axis_power_w.front().size() == t->time_s.size();
  };
  if (has_power(plus)) {
    files.power_plus_x = base + "power_+x.png";
    report::plot_axis_power(plus->time_s, plus->axis_power_w, prefix + ", +x", files.power_plus_x);
  }
  if (has_power(minus)) {
    files.power_minus_x = base + "power_-x.png";
    report::plot_axis_power(minus->time_s, minus->axis_power_w, prefix + ", -x", files.power_minus_x);
  }
  return files;
}

}  // namespace vpf::eval
