#include "trainer/eval/eval_runner.h"

#include <cmath>
#include <exception>

#include "pipeline/errors.h"
#include "pipeline/message_names.h"
#include "sim_publisher/camera/workbench.h"
#include "sim_publisher/env/sim_world.h"

namespace vpf::eval {
namespace {

void check_options(const EvalOptions& options) {
  check_eval_options(options);
  if (options.sim.workbench_image) {
    // The sim loads the image lazily at the first episode; check it now, so a typo fails
    // before any run with the file's name in the message.
    const sim::WorkbenchImage& image = *options.sim.workbench_image;
    try {
      sim::load_workbench_image(image.file, image.pixels_per_m,
                                Eigen::Vector2d(image.origin_col_px, image.origin_row_px));
    } catch (const std::exception& e) {
      throw InputError(std::string("eval: --workbench-image: ") + e.what());
    }
  }
}

sim::SimConfig world_config(const EvalOptions& options) {
  sim::SimConfig config = options.sim;
  config.path = options.path;  // the world validates (and so refuses) the path at construction
  config.quiet = true;
  return config;
}

}  // namespace

EvalRunner::EvalRunner(const EvalOptions& options) : options_(options) {
  check_options(options_);
  try {
    world_ = std::make_unique<sim::SimWorld>(world_config(options_));
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // PathError, a bad URDF: all bad input to eval
    throw InputError(std::string("eval: ") + e.what());
  }
}

EvalRunner::~EvalRunner() = default;

RunTrace EvalRunner::run_one(const Policy& policy, int direction, uint64_t seed) {
  sim::SimWorld& world = *world_;
  world.begin_episode(options_.path, direction, seed, options_.max_steps);
  const int side = options_.sim.camera.resolution_px;
  std::vector<uint8_t> image(static_cast<std::size_t>(side) * side * 3);
  const bool camera_frame = options_.sim.camera_frame_actions;

  RunTrace trace;
  trace.axis_power_w.resize(sim::kRobotDof);
  Eigen::Vector2d previous_step_m = Eigen::Vector2d::Zero();
  while (!world.episode().ended()) {
    world.observe(image.data());
    const Eigen::Vector2d step = policy(image.data(), previous_step_m);
    if (!step.allFinite())
      throw InputError("eval: the policy returned a non-finite step at step " +
                       std::to_string(world.episode().steps()));
    const task::StepOutcome outcome = world.apply(step, camera_frame, 0.0);
    previous_step_m = step;
    trace.x_m.push_back(world.tcp().x_m);
    trace.y_m.push_back(world.tcp().y_m);
    trace.error_mm.push_back(outcome.distance_m * 1e3);
    trace.progress.push_back(outcome.progress);
    trace.time_s.push_back(world.episode().duration_s());
    for (int axis = 0; axis < sim::kRobotDof; ++axis) trace.axis_power_w[axis].push_back(world.axes().power_w[axis]);
  }
  const task::EpisodeTracker& episode = world.episode();
  report::EvalRun& run = trace.run;
  run.direction = direction_name(direction);
  run.mean_error_mm = episode.mean_distance_m() * 1e3;
  run.duration_s = episode.duration_s();
  run.completed = episode.end_reason() == msg::END_PATH_COMPLETE;
  run.energy_j = episode.energy_j();
  run.seed = seed;
  run.steps = episode.steps();
  run.end_reason = end_reason_name(episode.end_reason());
  return trace;
}

std::vector<RunTrace> EvalRunner::run_all(const Policy& policy) {
  std::vector<RunTrace> traces;
  for (int i = 0; i < options_.runs; ++i) {
    const int direction = options_.direction != 0 ? options_.direction : (i % 2 == 0 ? +1 : -1);
    traces.push_back(run_one(policy, direction, options_.seed + static_cast<uint64_t>(i)));
  }
  return traces;
}

}  // namespace vpf::eval
