// The gateway and the simulation score a path through the same task library, so a
// trajectory the simulation drove (and scored) gets exactly the same rewards (Eq. 9),
// distances (Eq. 10), progress and end reasons when the gateway scores it: along the
// built-in test path and a CSV file, both directions, a run that completes, one that runs
// off the path and one that ends at the step limit.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "robot_gateway/gateway/gateway_config.h"
#include "robot_gateway/gateway/gateway_node.h"
#include "sim_publisher/env/sim_world.h"
#include "task/path/path_io.h"

namespace vpf {
namespace {

struct Recorded {
  std::vector<Eigen::Vector2d> tcp_m;       // after each step, as the sim measured it
  std::vector<task::StepOutcome> outcomes;  // what the sim scored
  Eigen::Vector2d start_m;
  uint32_t max_steps = 0;
};

// The expert's steps with a lateral wobble (and, with drift_m, a steady push off the path
// after step 40), driven through the simulated robot.
Recorded drive(sim::SimWorld& world, const std::string& path, int direction, double drift_m, uint32_t max_steps) {
  world.begin_episode(path, direction, 7, max_steps);
  Recorded r;
  r.start_m = world.tcp().position_m();
  r.max_steps = max_steps;  // 0: each env's default, which is the same rule
  for (int step = 0; !world.episode().ended(); ++step) {
    Eigen::Vector2d s = world.expert_step(false);
    const Eigen::Vector2d normal = Eigen::Vector2d(-s.y(), s.x()).normalized();
    s += normal * (0.004 * std::sin(0.7 * step) + (step > 40 ? drift_m : 0.0));
    r.outcomes.push_back(world.apply(s, false, 0.0));
    r.tcp_m.push_back(world.tcp().position_m());
  }
  return r;
}

void expect_gateway_scores_the_same(const Recorded& r, const std::string& path, int direction, double off_track_m) {
  gateway::GatewayConfig config;  // the gateway's defaults (as gateway.yaml) but for the off-track limit
  config.env.off_track_m = off_track_m;
  task::EpisodeTracker tracker;
  const task::Path travel = gateway::load_gateway_path(path, direction);
  tracker.begin(travel,
                gateway::gateway_episode_rules(config, gateway::gateway_max_steps(config, r.max_steps, &travel)),
                r.start_m);
  ASSERT_FALSE(r.outcomes.empty());
  for (size_t i = 0; i < r.tcp_m.size(); ++i) {
    const task::StepOutcome g = tracker.on_step(r.tcp_m[i], 0.032, 0.0);
    const task::StepOutcome& s = r.outcomes[i];
    ASSERT_EQ(g.distance_m, s.distance_m) << "step " << i;
    ASSERT_EQ(g.reward, s.reward) << "step " << i;
    ASSERT_EQ(g.progress, s.progress) << "step " << i;
    ASSERT_EQ(g.reason, s.reason) << "step " << i;
  }
}

class GatewayScoresLikeTheSim : public ::testing::Test {
 protected:
  static std::string csv_path() {
    const std::string file = ::testing::TempDir() + "/vpf_same_scoring.csv";
    std::ofstream out(file);
    out << "x_m,y_m\n";
    for (int i = 0; i <= 60; ++i) out << -0.3 + 0.01 * i << "," << 0.05 * std::sin(6.0 * (-0.3 + 0.01 * i)) << "\n";
    return file;
  }
};

TEST_F(GatewayScoresLikeTheSim, ACompletedRunOnTheTestPathInBothDirections) {
  sim::SimConfig config;
  config.path = "test";
  sim::SimWorld world(config);
  for (int direction : {+1, -1}) {
    const Recorded r = drive(world, "test", direction, 0.0, 0);
    ASSERT_EQ(r.outcomes.back().reason, msg::END_PATH_COMPLETE);
    expect_gateway_scores_the_same(r, "test", direction, config.off_track_m);
  }
}

TEST_F(GatewayScoresLikeTheSim, ARunOffTheTrackAndOneAtTheStepLimitOnACsvPath) {
  sim::SimConfig config;
  config.path = csv_path();
  config.off_track_m = 0.03;
  sim::SimWorld world(config);
  const Recorded off = drive(world, config.path, +1, 0.04, 0);
  ASSERT_EQ(off.outcomes.back().reason, msg::END_OFF_TRACK);
  expect_gateway_scores_the_same(off, config.path, +1, config.off_track_m);
  const Recorded limited = drive(world, config.path, -1, 0.0, 25);
  ASSERT_EQ(limited.outcomes.back().reason, msg::END_STEP_LIMIT);
  expect_gateway_scores_the_same(limited, config.path, -1, config.off_track_m);
}

}  // namespace
}  // namespace vpf
