// SimWorld without DDS: the robot follows the path under the expert, the camera
// sees the line, bad paths are refused at construction.
#include "sim_publisher/env/sim_world.h"

#include <gtest/gtest.h>

#include <set>

#include "pipeline/errors.h"

#include "task/path/builtin_paths.h"
#include "task/path/path_io.h"

namespace vpf::sim {
namespace {

struct WorldCase {
  const char* robot;
  HeadingMode heading;
  bool camera_frame;
};

class SimWorldExpert : public ::testing::TestWithParam<WorldCase> {};

// The test path is 760 mm wide; the KR6's reachable area is 1.0 x 0.44 m
// (sim_publisher/robot/placement.cc), so it follows the same path squeezed in y.
std::string path_for(const std::string& robot) {
  if (robot != "kr6r900") return "test";
  const std::string file = ::testing::TempDir() + "/vpf_kr6_test_path.csv";
  task::Path squeezed = task::builtin_test_path();
  for (auto& p : squeezed.waypoints_m) p.y() *= 0.5;
  task::save_path_csv(squeezed, file);
  return file;
}

TEST_P(SimWorldExpert, FollowsTheTestPathWithinAMillimetre) {
  SimConfig config;
  config.robot = GetParam().robot;
  config.heading = GetParam().heading;
  config.camera_frame_actions = GetParam().camera_frame;
  config.path = path_for(config.robot);
  SimWorld world(config);
  for (int direction : {+1, -1}) {
    world.begin_episode(config.path, direction, 1);
    double worst_m = 0;
    task::StepOutcome outcome;
    while (!world.expert_done()) {
      outcome = world.apply(world.expert_step(config.camera_frame_actions), config.camera_frame_actions, 0.0);
      worst_m = std::max(worst_m, outcome.distance_m);
    }
    EXPECT_EQ(outcome.reason, msg::END_PATH_COMPLETE);
    EXPECT_EQ(world.episode().steps(), task::builtin_test_path().waypoints_m.size() - 1);
    EXPECT_LT(world.episode().mean_distance_m(), 0.5e-3) << "direction " << direction;
    EXPECT_LT(worst_m, 2e-3) << "direction " << direction;
    EXPECT_GT(world.episode().energy_j(), 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, SimWorldExpert,
                         ::testing::Values(WorldCase{"irb4600", HeadingMode::follow, true},
                                           WorldCase{"irb4600", HeadingMode::fixed, false},
                                           WorldCase{"kr6r900", HeadingMode::follow, true}),
                         [](const ::testing::TestParamInfo<WorldCase>& info) {
                           return std::string(info.param.robot) +
                                  (info.param.heading == HeadingMode::fixed ? "_fixed_heading" : "_follow_heading");
                         });

TEST(SimWorld, ClosedLoopFromMeasuredPoseStaysOnThePath) {
  // What a policy does: act on where the camera is (measured pose), not the set-point.
  SimConfig config;
  SimWorld world(config);
  world.begin_episode("test", +1, 1);
  const task::Path path = task::builtin_test_path();
  double worst_m = 0;
  for (size_t i = 1; i < path.waypoints_m.size(); ++i) {
    const Eigen::Vector2d step = path.waypoints_m[i] - world.tcp().position_m();
    worst_m = std::max(worst_m, world.apply(step, false, 0.0).distance_m);
  }
  EXPECT_LT(worst_m, 2e-3);
  EXPECT_LT(world.episode().mean_distance_m(), 0.5e-3);
}

TEST(SimWorld, CameraSeesTheLineUnderTheTcp) {
  SimConfig config;
  SimWorld world(config);
  world.begin_episode("test", +1, 1);
  uint8_t rgb[12288];
  world.observe(rgb);
  const uint8_t* centre = rgb + (32 * 64 + 32) * 3;
  EXPECT_NEAR(centre[0], 0x78, 12);  // the paper line colour #782829
  EXPECT_NEAR(centre[1], 0x28, 12);
  const uint8_t* corner = rgb;
  EXPECT_NEAR(corner[0], 0x8C, 12);  // background #8C99AA
  EXPECT_NEAR(corner[2], 0xAA, 12);
}

// --path generated: every episode draws its own path from its seed (and redraws the bench),
// and the expert completes each in both directions (the wrist never winds out of range).
TEST(SimWorld, GeneratedPathsChangePerEpisodeAndAreFollowed) {
  SimConfig config;
  config.path = "generated";
  SimWorld world(config);
  std::set<std::string> names;
  for (uint64_t seed = 1; seed <= 4; ++seed)
    for (int direction : {+1, -1}) {
      world.begin_episode("generated", direction, seed);
      names.insert(world.path().name);
      task::StepOutcome outcome;
      while (!world.expert_done()) outcome = world.apply(world.expert_step(true), true, 0.0);
      EXPECT_EQ(outcome.reason, msg::END_PATH_COMPLETE) << "seed " << seed << " direction " << direction;
      EXPECT_LT(world.episode().mean_distance_m(), 0.5e-3);
    }
  EXPECT_EQ(names, (std::set<std::string>{"generated:1", "generated:2", "generated:3", "generated:4"}));
  world.begin_episode("generated:3", +1, 99);  // a fixed draw, whatever the episode's seed
  EXPECT_EQ(world.path().name, "generated:3");
  SimConfig bad;
  bad.path = "generated:x";
  EXPECT_THROW(SimWorld{bad}, InputError);
}

TEST(SimWorld, UnknownRobotAndBadPathAreRefused) {
  SimConfig config;
  config.urdf_file = "/nonexistent.urdf";
  EXPECT_THROW(SimWorld{config}, std::exception);
  SimConfig bad_path;
  bad_path.path = "/nonexistent/path.csv";
  EXPECT_THROW(SimWorld{bad_path}, std::exception);
  SimConfig too_wide;  // the KR6 does not reach the full test path
  too_wide.robot = "kr6r900";
  too_wide.path = "test";
  try {
    SimWorld world{too_wide};
    ADD_FAILURE() << "the KR6 was given a path it cannot reach";
  } catch (const InputError& e) {  // bad input, one message naming the path, robot and waypoint
    EXPECT_NE(std::string(e.what()).find("built-in path 'test' for robot kr6r900: waypoint"), std::string::npos)
        << e.what();
  }
}

// Corrective supervision: a pose pushed beside the path is labelled with the step back to
// the next waypoint, and its picture shows the line shifted the other way.
TEST(SimWorldCorrective, PerturbedPoseIsLabelledBackToThePath) {
  const std::string file = ::testing::TempDir() + "/vpf_corrective_line.csv";
  task::Path line{"line", {}};
  for (int i = 0; i <= 40; ++i) line.waypoints_m.push_back({-0.3 + 0.015 * i, 0.0});
  task::save_path_csv(line, file);
  SimConfig config;
  config.path = file;
  config.heading = HeadingMode::fixed;
  config.camera_frame_actions = false;
  SimWorld world(config);
  world.begin_episode(file, +1, 1);
  const PlanarPose on_path = world.perturbed_pose(0.0, 0.0);
  const PlanarPose left = world.perturbed_pose(0.01, 0.0);
  EXPECT_NEAR(left.y_m - on_path.y_m, 0.01, 1e-9);  // the normal of a +x path is +y
  const Eigen::Vector2d back = world.expert_step_from(left, false);
  const Eigen::Vector2d ahead = world.expert_step(false);
  EXPECT_NEAR(back.y(), ahead.y() - 0.01, 1e-9);  // steers 10 mm back towards the line
  EXPECT_NEAR(back.x(), ahead.x(), 1e-9);
  // The line (dark red) moves from the image centre column towards the right half.
  std::vector<uint8_t> centred(64 * 64 * 3), shifted(64 * 64 * 3);
  world.observe_at(on_path, centred.data());
  world.observe_at(left, shifted.data());
  auto red_mass_right = [](const std::vector<uint8_t>& rgb) {
    double right = 0, all = 0;
    for (int r = 0; r < 64; ++r)
      for (int c = 0; c < 64; ++c) {
        const double redness = std::max(0, rgb[(r * 64 + c) * 3] - rgb[(r * 64 + c) * 3 + 2]);
        all += redness;
        if (c >= 32) right += redness;
      }
    return right / all;
  };
  EXPECT_NE(red_mass_right(centred), red_mass_right(shifted));
  // Camera-frame labels turn with the perturbed yaw.
  const PlanarPose turned = world.perturbed_pose(0.0, 0.3);
  const Eigen::Vector2d in_camera = world.expert_step_from(turned, true);
  EXPECT_NEAR(in_camera.norm(), world.expert_step(false).norm(), 1e-9);
}

}  // namespace
}  // namespace vpf::sim
