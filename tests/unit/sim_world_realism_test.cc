// SimWorld under realism profiles: `ideal` is the world of before, kr6-rsi changes what the
// camera sees and where the TCP goes, repeatably per seed; the expert still completes the
// training and test paths; the image shows the TCP a delay earlier, through the mount.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "sim_publisher/env/pose_history.h"
#include "sim_publisher/env/sim_world.h"
#include "task/path/builtin_paths.h"
#include "task/path/path_io.h"

namespace vpf::sim {
namespace {

SimConfig with_realism(const std::string& profile) {
  SimConfig config;
  config.realism = parse_realism(profile);
  config.camera.noise_sd = config.realism.noise_sd;  // as sim_cli.cc does without --noise
  return config;
}

struct Digest {  // everything a run produces, for exact comparisons
  std::vector<uint8_t> images;
  std::vector<double> numbers;
  bool operator==(const Digest&) const = default;
};

Digest expert_run(const SimConfig& config, const std::string& path, int direction, uint64_t seed, int steps) {
  SimWorld world(config);
  world.begin_episode(path, direction, seed);
  Digest d;
  std::vector<uint8_t> rgb(12288);
  for (int k = 0; k < steps && !world.episode().ended(); ++k) {
    world.observe(rgb.data());
    d.images.insert(d.images.end(), rgb.begin(), rgb.end());
    const task::StepOutcome o = world.apply(world.expert_step(true), true, 0.0);
    d.numbers.insert(d.numbers.end(), {o.distance_m, o.reward, o.progress, world.tcp().x_m, world.tcp().y_m,
                                       world.tcp().yaw_rad, world.axes().power_w.sum()});
  }
  return d;
}

double mean_abs_difference(const uint8_t* a, const uint8_t* b, size_t n) {
  double sum = 0;
  for (size_t i = 0; i < n; ++i) sum += std::abs(int(a[i]) - int(b[i]));
  return sum / n;
}

TEST(SimWorldRealism, IdealIsTheWorldOfBefore) {
  SimConfig plain;
  plain.camera.noise_sd = 4;  // noise stays the plain camera's, in both
  SimConfig ideal = with_realism("ideal:noise_sd=4");
  EXPECT_FALSE(SimWorld(ideal).realistic());
  EXPECT_TRUE(expert_run(plain, "test", +1, 3, 400) == expert_run(ideal, "test", +1, 3, 400));
}

TEST(SimWorldRealism, Kr6RsiChangesOutcomesAndRepeatsPerSeed) {
  const SimConfig kr6 = with_realism("kr6-rsi");
  EXPECT_TRUE(SimWorld(kr6).realistic());
  const Digest a = expert_run(kr6, "test", +1, 3, 60);
  const Digest b = expert_run(kr6, "test", +1, 3, 60);
  EXPECT_TRUE(a == b);
  const Digest other_seed = expert_run(kr6, "test", +1, 4, 60);
  EXPECT_NE(a.images, other_seed.images);  // mount jitter, lighting, noise
  const Digest ideal = expert_run(SimConfig{}, "test", +1, 3, 60);
  EXPECT_NE(a.images, ideal.images);
  EXPECT_NE(a.numbers, ideal.numbers);
}

TEST(SimWorldRealism, StreamingTheTcpLagsTheGoalAndIsStillMovingAtTheEndOfAStep) {
  SimWorld world(with_realism("kr6-rsi-stream:frame_drop_p=0"));  // a lost frame lengthens a step
  world.begin_episode("test", +1, 1);
  for (int k = 0; k < 20; ++k) world.apply(world.expert_step(true), true, 0.0);
  EXPECT_GT((world.goal().position_m() - world.tcp().position_m()).norm(), 1e-3);
  EXPECT_GT(world.axes().velocity_rad_s.norm(), 0.01);
  EXPECT_EQ(world.sim_time_ns(), 20 * 32'000'000);  // a step is a control step
}

// kr6-rsi is the shipped gateway in settle mode: every step ends with the commands and the
// arm on the goal (0.5 mm), and lasts as long as the arm needs at 0.25 m/s and 2 m/s^2, plus
// the camera's 22 ms; the frame after it shows the arm at rest.
TEST(SimWorldRealism, SettlingEveryStepEndsOnItsGoalAtRestAndTakesTheArmsTime) {
  SimWorld world(with_realism("kr6-rsi:noise_sd=0"));
  world.begin_episode("test", +1, 1);
  int64_t before_ns = world.sim_time_ns();
  std::vector<uint8_t> image(12288), again(12288);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector2d step = world.expert_step(true);
    world.apply(step, true, 0.0);
    EXPECT_LE((world.goal().position_m() - world.tcp().position_m()).norm(), 0.0005 + 1e-6) << k;
    const double step_s = (world.sim_time_ns() - before_ns) * 1e-9;
    before_ns = world.sim_time_ns();
    // At least the time of a triangle profile under 2 m/s^2 (the ~10 mm steps of the test
    // path stay under 0.25 m/s) and the camera's; well under the 2 s step timeout.
    const double distance_m = step.norm();
    EXPECT_GE(step_s, 2 * std::sqrt(distance_m / 2.0) + 0.022 - 1e-9) << k;
    EXPECT_LT(step_s, 0.5) << k;
    world.observe(image.data());
    world.observe(again.data());
    EXPECT_EQ(image, again);  // at rest: no blur, and nothing moves between two looks
  }
  std::printf("kr6-rsi (settle): 20 expert steps in %.3f s of sim time\n", world.sim_time_ns() * 1e-9);
}

// Run the expert as `vpf eval --expert` does (until the episode ends) and return the mean
// distance to the path; the test paths of paper 7 on the IRB 4600, both directions.
double expert_mean_distance_m(const SimConfig& config, const std::string& path, int direction, msg::EndReason& end) {
  SimWorld world(config);
  world.begin_episode(path, direction, 1);
  while (!world.episode().ended()) world.apply(world.expert_step(true), true, 0.0);
  end = world.episode().end_reason();
  return world.episode().mean_distance_m();
}

TEST(SimWorldRealism, TheExpertCompletesTrainingAndTestPathsUnderEveryProfile) {
  for (const char* profile : {"ideal", "kr6-rsi", "kr6-rsi-stream", "harsh"}) {
    for (const char* path : {"train", "test"}) {
      for (int direction : {+1, -1}) {
        msg::EndReason end = msg::END_NONE;
        const double mean_m = expert_mean_distance_m(with_realism(profile), path, direction, end);
        std::printf("expert, %-14s %-5s %s: mean distance %.4f mm, %s\n", profile, path, direction > 0 ? "+x" : "-x",
                    mean_m * 1e3, end == msg::END_PATH_COMPLETE ? "complete" : "NOT complete");
        EXPECT_EQ(end, msg::END_PATH_COMPLETE) << profile << " " << path << " " << direction;
        EXPECT_LT(mean_m, 0.01) << profile << " " << path;  // within Eq. 9's best band
      }
    }
  }
}

TEST(SimWorldRealism, ExpertModeEndsWithThePathCompleteAfterSettling) {
  SimConfig config = with_realism("kr6-rsi");
  config.path = "test";
  SimWorld world(config);
  world.begin_episode("test", -1, 1);
  task::StepOutcome outcome;
  uint32_t steps = 0;
  while (!world.expert_done()) {  // the loop of `vpf sim --mode expert`
    outcome = world.apply(world.expert_step(true), true, 0.0);
    ++steps;
  }
  EXPECT_EQ(outcome.reason, msg::END_PATH_COMPLETE);
  const size_t waypoint_steps = task::builtin_test_path().waypoints_m.size() - 1;
  EXPECT_GE(steps, waypoint_steps);
  EXPECT_LE(steps, waypoint_steps + 5);  // a few zero steps while the TCP settles
  std::printf("expert mode, kr6-rsi test -x: %u steps for %zu waypoint steps\n", steps, waypoint_steps);
}

TEST(SimWorldRealism, TheKr6UnderKr6RsiFollowsTheTestPathSqueezedIntoItsReach) {
  // The profile leaves the kinematic model alone: the KR6 reaches only 1.0 x 0.44 m.
  const std::string file = ::testing::TempDir() + "/vpf_kr6_realism_path.csv";
  task::Path squeezed = task::builtin_test_path();
  for (auto& p : squeezed.waypoints_m) p.y() *= 0.5;
  task::save_path_csv(squeezed, file);
  SimConfig config = with_realism("kr6-rsi");
  config.robot = "kr6r900";
  config.path = file;
  for (int direction : {+1, -1}) {
    msg::EndReason end = msg::END_NONE;
    const double mean_m = expert_mean_distance_m(config, file, direction, end);
    EXPECT_EQ(end, msg::END_PATH_COMPLETE) << direction;
    EXPECT_LT(mean_m, 0.002) << direction;
  }
}

TEST(SimWorldRealism, TheImageShowsTheTcpADelayEarlier) {
  // Streaming with an unlimited arm and only a one-step delay: the image at step k is the
  // ideal image at k - 1.
  SimWorld delayed(with_realism("ideal:motion=stream,delay_s=0.032"));
  SimWorld ideal(SimConfig{});
  delayed.begin_episode("test", +1, 1);
  ideal.begin_episode("test", +1, 1);
  std::vector<uint8_t> before(12288), now(12288), seen(12288);
  ideal.observe(now.data());
  for (int k = 0; k < 30; ++k) {
    before = now;
    ideal.apply(ideal.expert_step(true), true, 0.0);
    delayed.apply(delayed.expert_step(true), true, 0.0);
    ideal.observe(now.data());
    delayed.observe(seen.data());
    EXPECT_LT(mean_abs_difference(seen.data(), before.data(), seen.size()), 0.05) << k;
  }
  EXPECT_GT(mean_abs_difference(before.data(), now.data(), now.size()), 1.0);  // the scene moves
}

// A camera mounted higher than measured sees a larger footprint: the image is the ideal
// camera's with that footprint.
TEST(SimWorldRealism, AScaleErrorIsACameraWithALargerFootprint) {
  SimWorld scaled(with_realism("ideal:camera_scale_error=0.05"));
  SimConfig wide;
  wide.camera.footprint_m *= 1.05;
  SimWorld ideal(wide), plain(SimConfig{});
  for (SimWorld* w : {&scaled, &ideal, &plain}) w->begin_episode("test", +1, 1);
  std::vector<uint8_t> seen(12288), expected(12288), nominal(12288);
  scaled.observe(seen.data());
  ideal.observe(expected.data());
  plain.observe(nominal.data());
  EXPECT_EQ(seen, expected);
  EXPECT_GT(mean_abs_difference(seen.data(), nominal.data(), seen.size()), 0.1);
}

// Frames the camera loses make a settle step a frame period (1 / camera_fps) longer; frames it
// repeats make a streaming image a frame period older; and both happen as often as asked.
TEST(SimWorldRealism, LostFramesCostAFramePeriodAndRepeatedOnesShowTheArmAFrameEarlier) {
  const std::string exact = "kr6-rsi:noise_sd=0,delay_jitter_s=0,frame_repeat_p=0,frame_drop_p=";
  SimWorld steady(with_realism(exact + "0")), dropping(with_realism(exact + "0.5"));
  steady.begin_episode("test", +1, 1);
  dropping.begin_episode("test", +1, 1);
  for (int k = 0; k < 40; ++k) {
    steady.apply(steady.expert_step(true), true, 0.0);
    dropping.apply(dropping.expert_step(true), true, 0.0);
  }
  const double lost_s = (dropping.sim_time_ns() - steady.sim_time_ns()) * 1e-9;
  const double frame_s = 0.016;  // 1 / 60 s in whole 4 ms cycles
  EXPECT_GE(lost_s, 10 * frame_s - 0.01) << "about 20 of 40 frames lost";
  EXPECT_LE(lost_s, 30 * frame_s + 0.01);

  // Streaming with an unlimited arm, no delay and a frame period of one control step: each
  // image is the ideal one of this step or, repeated, of the step before.
  SimWorld repeating(with_realism("ideal:motion=stream,frame_repeat_p=0.5,camera_fps=31.25"));
  SimWorld ideal(SimConfig{});
  repeating.begin_episode("test", +1, 1);
  ideal.begin_episode("test", +1, 1);
  std::vector<uint8_t> before(12288), now(12288), seen(12288);
  ideal.observe(now.data());
  int repeated = 0, fresh = 0;
  for (int k = 0; k < 40; ++k) {
    before = now;
    ideal.apply(ideal.expert_step(true), true, 0.0);
    repeating.apply(repeating.expert_step(true), true, 0.0);
    ideal.observe(now.data());
    repeating.observe(seen.data());
    const bool is_fresh = mean_abs_difference(seen.data(), now.data(), seen.size()) < 0.05;
    const bool is_old = mean_abs_difference(seen.data(), before.data(), seen.size()) < 0.05;
    EXPECT_TRUE(is_fresh || is_old) << k;
    fresh += is_fresh;
    repeated += is_old && !is_fresh;
  }
  EXPECT_GE(repeated, 8);
  EXPECT_GE(fresh, 8);
}

TEST(SimWorldRealism, TheMountShiftsAndTurnsTheView) {
  SimWorld mounted(with_realism("ideal:mount_x_m=0.003,mount_yaw_rad=0.02"));
  SimWorld ideal(SimConfig{});
  mounted.begin_episode("test", +1, 1);
  ideal.begin_episode("test", +1, 1);
  const PlanarPose tcp = ideal.tcp();
  const Eigen::Vector2d right = task::camera_to_workbench({0.003, 0.0}, tcp.yaw_rad);
  std::vector<uint8_t> seen(12288), expected(12288);
  mounted.observe(seen.data());
  ideal.observe_at({tcp.x_m + right.x(), tcp.y_m + right.y(), tcp.yaw_rad + 0.02}, expected.data());
  EXPECT_EQ(seen, expected);
  // The reward stays the TCP's: at rest on the path.
  EXPECT_NEAR(mounted.apply({0, 0}, true, 0.0).distance_m, 0.0, 1e-4);
}

TEST(SimWorldRealism, CorrectiveSamplesShiftTheRealisticView) {
  SimWorld world(with_realism("kr6-rsi:noise_sd=0"));
  world.begin_episode("test", +1, 1);
  for (int k = 0; k < 10; ++k) world.apply(world.expert_step(true), true, 0.0);
  std::vector<uint8_t> on_path(12288), via_goal(12288), off_path(12288);
  world.observe(on_path.data());
  world.observe_at(world.perturbed_pose(0.0, 0.0), via_goal.data());
  world.observe_at(world.perturbed_pose(0.01, 0.0), off_path.data());
  EXPECT_EQ(on_path, via_goal);  // no perturbation: the same delayed, blurred view
  EXPECT_GT(mean_abs_difference(on_path.data(), off_path.data(), on_path.size()), 1.0);
  const Eigen::Vector2d back = world.expert_step_from(world.perturbed_pose(0.01, 0.0), false);
  EXPECT_NEAR((back - world.expert_step(false)).norm(), 0.01, 1e-9);
}

// Streaming, a corrective label takes back only the gain's share of the offset (the image is
// two steps old there); settling, all of it, as before.
TEST(SimWorldRealism, CorrectiveLabelsTakeBackTheGainsShareOfTheOffset) {
  for (const char* profile : {"kr6-rsi", "kr6-rsi-stream"}) {
    SimWorld world(with_realism(profile));
    world.begin_episode("test", +1, 1);
    for (int k = 0; k < 5; ++k) world.apply(world.expert_step(true), true, 0.0);
    const PlanarPose off = world.perturbed_pose(0.01, 0.0);
    const Eigen::Vector2d back = world.corrective_step_from(off, false) - world.expert_step(false);
    EXPECT_NEAR(back.norm(), 0.01 * world.corrective_gain(), 1e-12) << profile;
    EXPECT_NEAR(world.corrective_gain(), std::string(profile) == "kr6-rsi" ? 1.0 : 0.309, 1e-3) << profile;
  }
}

// Domain randomisation of the cell: each episode its own lag, delay and acceleration, from
// its seed, so settle steps last differently per seed and the same per seed.
TEST(SimWorldRealism, ARandomisedCellDiffersPerEpisodeSeedAndRepeatsPerSeed) {
  SimConfig config = with_realism("kr6-rsi:frame_drop_p=0,delay_jitter_s=0");
  config.randomise_cell = 0.3;
  auto episode_s = [&](uint64_t seed) {
    SimWorld world(config);
    world.begin_episode("test", +1, seed);
    for (int k = 0; k < 10; ++k) world.apply(world.expert_step(true), true, 0.0);
    return world.sim_time_ns();
  };
  EXPECT_EQ(episode_s(3), episode_s(3));
  EXPECT_NE(episode_s(3), episode_s(4));
}

// A policy that reads the TCP pose perfectly off the image it is shown (stream: the pose
// delay_s earlier; settle: the arm at rest) and steps from there to the next waypoint. Its
// steps chain onto the goal, which streaming runs ahead of the lagging TCP: what the delay
// and the lag cost a view-only policy, and what settling saves it.
double view_only_policy_mean_distance_m(const std::string& profile, int direction, msg::EndReason& end) {
  const SimConfig config = with_realism(profile);
  const bool settles = config.realism.motion == gateway::MotionMode::kSettle;
  SimWorld world(config);
  world.begin_episode("test", direction, 1);
  PoseHistory shown(1.0);
  shown.reset(0.0, world.tcp());
  const auto& waypoints = world.path().waypoints_m;
  for (size_t next = 1; !world.episode().ended(); ++next) {
    const double t_s = world.sim_time_ns() * 1e-9;
    const Eigen::Vector2d seen_m = shown.at(settles ? t_s : t_s - config.realism.delay_s).position_m();
    world.apply(waypoints[std::min(next, waypoints.size() - 1)] - seen_m, false, 0.0);
    shown.push(world.sim_time_ns() * 1e-9, world.tcp());
  }
  end = world.episode().end_reason();
  return world.episode().mean_distance_m();
}

TEST(SimWorldRealism, AViewOnlyPolicyFeelsTheDelayAndTheLagWhenStreamingAndNotWhenSettling) {
  msg::EndReason end = msg::END_NONE;
  double ideal_m = 0;
  for (const char* profile : {"ideal", "kr6-rsi", "kr6-rsi-stream", "harsh"}) {
    const double mean_m = view_only_policy_mean_distance_m(profile, +1, end);
    std::printf("view-only policy, %-18s test +x: mean distance %.2f mm, %s\n", profile, mean_m * 1e3,
                end == msg::END_PATH_COMPLETE ? "complete" : "NOT complete");
    const std::string name = profile;
    if (name == "ideal") ideal_m = mean_m;
    if (name == "ideal" || name == "kr6-rsi") {
      EXPECT_EQ(end, msg::END_PATH_COMPLETE) << profile;
      EXPECT_LT(mean_m, ideal_m + 0.5e-3) << profile;  // settling: the arm within 0.5 mm of each goal
    } else {
      EXPECT_GT(mean_m, 10 * ideal_m + 1e-3) << profile;
    }
  }
}

}  // namespace
}  // namespace vpf::sim
