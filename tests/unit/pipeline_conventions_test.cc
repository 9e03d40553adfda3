// The conventions a checkpoint records and an env advertises: their text round-trips, a
// malformed text is one clear error, and a policy is paired only with an env that agrees
// on everything that shapes its images (heading, footprint, image size, step, turn).
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/conventions.h"
#include "pipeline/errors.h"

namespace vpf {
namespace {

Conventions sim_defaults() {
  Conventions c;
  c.heading = "follow";
  c.camera_footprint_m = 0.096;
  c.image_width_px = c.image_height_px = 64;
  c.control_step_s = 0.032;
  c.max_turn_per_step_rad = 4.0 * 0.032;
  c.robot = "irb4600";
  return c;
}

TEST(Conventions, TextRoundTrips) {
  const Conventions c = sim_defaults();
  const Conventions back = conventions_from_text(to_text(c), "test");
  EXPECT_EQ(back.heading, "follow");
  EXPECT_DOUBLE_EQ(back.camera_footprint_m, 0.096);
  EXPECT_EQ(back.image_width_px, 64u);
  EXPECT_EQ(back.image_height_px, 64u);
  EXPECT_DOUBLE_EQ(back.control_step_s, 0.032);
  EXPECT_NEAR(back.max_turn_per_step_rad, 0.128, 1e-9);
  EXPECT_EQ(back.robot, "irb4600");
  EXPECT_TRUE(convention_mismatch(c, back).empty());
}

TEST(Conventions, AnEmptyTextIsUnknownAndMatchesAnything) {
  const Conventions unknown = conventions_from_text("", "test");
  EXPECT_FALSE(unknown.known());
  EXPECT_TRUE(convention_mismatch(unknown, sim_defaults()).empty());
  EXPECT_TRUE(convention_mismatch(sim_defaults(), unknown).empty());
}

TEST(Conventions, MalformedTextIsOneErrorNamingWhere) {
  for (const char* bad : {"heading=sideways", "camera_footprint_m=wide", "image_px=64", "colour=red", "heading"}) {
    try {
      conventions_from_text(bad, "ckpt.ckpt");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("ckpt.ckpt"), std::string::npos) << e.what();
    }
  }
}

TEST(Conventions, EachDifferenceThatShapesTheImageIsNamed) {
  const Conventions policy = sim_defaults();
  Conventions env = policy;
  env.heading = "fixed";
  env.camera_footprint_m = 0.120;
  const std::string why = convention_mismatch(policy, env);
  EXPECT_NE(why.find("heading follow (policy) vs fixed (env)"), std::string::npos) << why;
  EXPECT_NE(why.find("camera footprint 96 mm (policy) vs 120 mm (env)"), std::string::npos) << why;
  env = policy;
  env.image_width_px = env.image_height_px = 128;
  EXPECT_NE(convention_mismatch(policy, env).find("image size 64x64"), std::string::npos);
  env = policy;
  env.control_step_s = 0.012;
  EXPECT_NE(convention_mismatch(policy, env).find("control step 32 ms (policy) vs 12 ms (env)"), std::string::npos);
  env = policy;
  env.max_turn_per_step_rad = 0.05;
  EXPECT_NE(convention_mismatch(policy, env).find("largest turn per step"), std::string::npos);
}

TEST(Conventions, TheGatewaysSettlingStepAndAnotherRobotAreNotRefused) {
  const Conventions policy = sim_defaults();
  Conventions gateway = policy;
  gateway.control_step_s = 0;  // a step lasts until the TCP settles
  gateway.robot = "kr6r900";
  gateway.camera_footprint_m = 0.0965;  // the same camera, measured with a ruler: within 2 %
  EXPECT_TRUE(convention_mismatch(policy, gateway).empty()) << convention_mismatch(policy, gateway);
  EXPECT_NE(robot_note(policy, gateway).find("irb4600"), std::string::npos);
  EXPECT_TRUE(robot_note(policy, policy).empty());
}

TEST(Conventions, AFixedHeadingPolicyIgnoresTheTurnLimit) {
  Conventions policy = sim_defaults();
  policy.heading = "fixed";
  Conventions env = policy;
  env.max_turn_per_step_rad = 0.01;
  EXPECT_TRUE(convention_mismatch(policy, env).empty());
}

}  // namespace
}  // namespace vpf
