// Closed-loop evaluation in the in-process sim: the expert as an oracle policy follows a
// straight line with ~0 mm error in both directions; a policy that stands still never
// completes; one that drifts sideways has a larger error; the runs aggregate as the
// eval file says; bad input fails before any run with the file named.
#include "trainer/eval/eval_runner.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "pipeline/errors.h"
#include "sim_publisher/camera/workbench.h"
#include "sim_publisher/env/sim_world.h"
#include "task/path/path_io.h"
#include "trainer/eval/eval_figures.h"
#include "trainer/report/eval_json.h"

namespace vpf::eval {
namespace {

// A straight line along x, 60 cm, waypoints 1 cm apart.
task::Path straight_line() {
  task::Path path{"straight", {}};
  for (int i = 0; i <= 60; ++i) path.waypoints_m.emplace_back(-0.3 + 0.01 * i, 0.05);
  return path;
}

std::string straight_line_csv() {
  const std::string file = ::testing::TempDir() + "/vpf_eval_straight.csv";
  task::save_path_csv(straight_line(), file);
  return file;
}

EvalOptions line_options(int runs = 2) {
  EvalOptions options;
  options.path = straight_line_csv();
  options.runs = runs;
  options.policy_name = "expert";
  return options;
}

Policy oracle(const EvalRunner& runner) {
  return [&runner](const uint8_t*, const Eigen::Vector2d&) {
    return runner.world().expert_step(runner.options().sim.camera_frame_actions);
  };
}

TEST(EvalRunner, OracleFollowsAStraightLineInBothDirections) {
  EvalRunner runner(line_options(2));
  const std::vector<RunTrace> traces = runner.run_all(oracle(runner));
  ASSERT_EQ(traces.size(), 2u);
  EXPECT_EQ(traces[0].run.direction, "+x");
  EXPECT_EQ(traces[1].run.direction, "-x");
  for (const RunTrace& t : traces) {
    EXPECT_TRUE(t.run.completed) << t.run.direction << " ended " << t.run.end_reason;
    EXPECT_EQ(t.run.end_reason, "path_complete");
    EXPECT_LT(t.run.mean_error_mm, 2.0) << t.run.direction;
    // About one waypoint per step: 60 steps of 32 ms (the last cm is within tolerance).
    EXPECT_NEAR(t.run.duration_s, t.run.steps * 0.032, 1e-9);
    EXPECT_GE(t.run.steps, 55u);
    EXPECT_LE(t.run.steps, 61u);
    EXPECT_GT(t.run.energy_j, 0.0);
    ASSERT_EQ(t.error_mm.size(), t.run.steps);
    ASSERT_EQ(t.x_m.size(), t.run.steps);
    ASSERT_EQ(t.axis_power_w.size(), 6u);
    EXPECT_EQ(t.axis_power_w[0].size(), t.run.steps);
    // The recorded errors are the ones the run's mean is made of.
    double sum = 0;
    for (double e : t.error_mm) sum += e;
    EXPECT_NEAR(sum / t.error_mm.size(), t.run.mean_error_mm, 1e-9);
    // Energy is the integral of the recorded axis power.
    double energy = 0;
    for (const auto& axis : t.axis_power_w)
      for (double p : axis) energy += p * 0.032;
    EXPECT_NEAR(energy, t.run.energy_j, 1e-6 * t.run.energy_j);
  }
  // +x ends at the line's +x end, -x at its start.
  EXPECT_NEAR(traces[0].x_m.back(), 0.3, 0.015);
  EXPECT_NEAR(traces[1].x_m.back(), -0.3, 0.015);
}

TEST(EvalRunner, StandingStillNeverCompletes) {
  EvalOptions options = line_options(1);
  options.max_steps = 40;
  EvalRunner runner(options);
  const RunTrace t =
      runner.run_one([](const uint8_t*, const Eigen::Vector2d&) { return Eigen::Vector2d::Zero(); }, +1, 1);
  EXPECT_FALSE(t.run.completed);
  EXPECT_EQ(t.run.end_reason, "step_limit");
  EXPECT_EQ(t.run.steps, 40u);
  EXPECT_LT(t.progress.back(), 0.05);
}

TEST(EvalRunner, SidewaysDriftHasALargerError) {
  EvalRunner runner(line_options(1));
  const Policy expert = oracle(runner);
  const double oracle_mm = runner.run_one(expert, +1, 1).run.mean_error_mm;
  // 5 mm to the right of the image (the camera faces the travel direction) every step.
  const RunTrace drift = runner.run_one(
      [&](const uint8_t* rgb, const Eigen::Vector2d& previous) {
        return Eigen::Vector2d(expert(rgb, previous) + Eigen::Vector2d(0.005, 0));
      },
      +1, 1);
  EXPECT_GT(drift.run.mean_error_mm, oracle_mm + 2.0) << "oracle " << oracle_mm;
  EXPECT_GT(drift.run.mean_error_mm, 3.0);
}

TEST(EvalRunner, ThePolicyIsGivenTheStepItTookLast) {
  // What a direction cue is computed from: zero at each run's first step, then exactly the
  // policy's previous answer (not the step the robot made of it).
  EvalRunner runner(line_options(2));
  std::vector<Eigen::Vector2d> given, returned;
  int call = 0;
  const Policy counting = [&](const uint8_t*, const Eigen::Vector2d& previous) {
    given.push_back(previous);
    returned.emplace_back(0.004 + 1e-4 * (call % 7), 0.001 * (call % 3));
    ++call;
    return returned.back();
  };
  const std::vector<RunTrace> traces = runner.run_all(counting);
  ASSERT_EQ(traces.size(), 2u);
  const size_t first_run_steps = traces[0].run.steps;
  ASSERT_GT(first_run_steps, 2u);
  ASSERT_EQ(given.size(), first_run_steps + traces[1].run.steps);
  EXPECT_EQ(given[0], Eigen::Vector2d::Zero());
  EXPECT_EQ(given[first_run_steps], Eigen::Vector2d::Zero()) << "a new run starts without a previous step";
  for (size_t i = 1; i < first_run_steps; ++i) EXPECT_EQ(given[i], returned[i - 1]) << "step " << i;
}

TEST(EvalRunner, RunsAggregateIntoTheEvalFile) {
  EvalOptions options = line_options(4);
  options.seed = 7;
  EvalRunner runner(options);
  const std::vector<RunTrace> traces = runner.run_all(oracle(runner));
  const report::EvalResult result = to_eval_result(options, traces);
  ASSERT_EQ(result.runs.size(), 4u);
  EXPECT_EQ(result.policy, "expert");
  EXPECT_EQ(result.path, options.path);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(result.runs[i].direction, i % 2 ? "-x" : "+x");
    EXPECT_EQ(result.runs[i].seed, 7u + i);
  }
  const report::EvalSummary s = report::summarise(result);
  double mean = 0, max = 0;
  for (const auto& run : result.runs) mean += run.mean_error_mm / 4, max = std::max(max, run.mean_error_mm);
  EXPECT_NEAR(s.error_mm.mean, mean, 1e-12);
  EXPECT_DOUBLE_EQ(s.error_mm.max, max);
  EXPECT_EQ(s.duration_s.n, 4u);
  EXPECT_DOUBLE_EQ(s.completion_rate, 1.0);
  // Same path and policy, no noise: both +x runs are identical, whatever their seeds.
  EXPECT_DOUBLE_EQ(result.runs[0].mean_error_mm, result.runs[2].mean_error_mm);

  const std::string file = ::testing::TempDir() + "/vpf_eval_oracle.json";
  report::write_eval_json(result, file);
  EXPECT_EQ(report::read_eval_json(file).runs.size(), 4u);

  const std::string dir = ::testing::TempDir() + "/vpf_eval_figures";
  std::filesystem::create_directories(dir);
  const EvalFigureFiles files = write_eval_figures(straight_line(), traces, dir, "expert");
  for (const std::string& png : {files.trajectory, files.error, files.power_plus_x, files.power_minus_x})
    EXPECT_FALSE(cv::imread(png).empty()) << png;
}

TEST(EvalRunner, WorkbenchImageIsPassedThrough) {
  // The drawn bench saved as a photo: the expert follows it exactly as on the drawn one.
  const sim::WorkbenchTexture texture = sim::draw_workbench(straight_line(), sim::WorkbenchStyle{});
  cv::Mat bgr;
  cv::cvtColor(texture.rgb, bgr, cv::COLOR_RGB2BGR);
  const std::string photo = ::testing::TempDir() + "/vpf_eval_bench.png";
  ASSERT_TRUE(cv::imwrite(photo, bgr));
  EvalOptions options = line_options(1);
  options.sim.workbench_image =
      sim::WorkbenchImage{photo, texture.pixels_per_m, texture.origin_px.x(), texture.origin_px.y()};
  EvalRunner runner(options);
  uint8_t centre_seen[3] = {0, 0, 0};
  const RunTrace t = runner.run_one(
      [&](const uint8_t* rgb, const Eigen::Vector2d&) {
        std::copy(rgb + (32 * 64 + 32) * 3, rgb + (32 * 64 + 32) * 3 + 3, centre_seen);
        return runner.world().expert_step(true);
      },
      +1, 1);
  EXPECT_TRUE(t.run.completed);
  EXPECT_NEAR(centre_seen[0], 0x78, 16);  // the line colour #782829 under the TCP
  EXPECT_NEAR(centre_seen[1], 0x28, 16);
  EXPECT_EQ(to_eval_result(options, {t}).workbench, photo);
}

std::string construction_error(const EvalOptions& options) {
  try {
    EvalRunner runner(options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(EvalRunner, BadInputFailsBeforeAnyRunNamingTheFile) {
  EvalOptions missing = line_options();
  missing.sim.workbench_image = sim::WorkbenchImage{"/nonexistent/bench.jpg", 1000, 0, 0};
  EXPECT_NE(construction_error(missing).find("'/nonexistent/bench.jpg' does not exist"), std::string::npos)
      << construction_error(missing);

  const std::string garbage = ::testing::TempDir() + "/vpf_eval_garbage.png";
  std::ofstream(garbage) << "not an image";
  EvalOptions unreadable = line_options();
  unreadable.sim.workbench_image = sim::WorkbenchImage{garbage, 1000, 0, 0};
  EXPECT_NE(construction_error(unreadable).find("could not be read"), std::string::npos)
      << construction_error(unreadable);

  EvalOptions bad_path = line_options();
  bad_path.path = "/nonexistent/path.csv";
  EXPECT_NE(construction_error(bad_path).find("/nonexistent/path.csv"), std::string::npos)
      << construction_error(bad_path);

  EvalOptions no_runs = line_options(0);
  EXPECT_NE(construction_error(no_runs).find("--runs"), std::string::npos);
  EvalOptions turning = line_options();
  turning.sim.heading = sim::HeadingMode::action;
  EXPECT_NE(construction_error(turning).find("--heading action"), std::string::npos);

  EvalRunner runner(line_options(1));
  EXPECT_THROW(runner.run_one([](const uint8_t*, const Eigen::Vector2d&) { return Eigen::Vector2d(NAN, 0); }, +1, 1),
               InputError);
}

}  // namespace
}  // namespace vpf::eval
