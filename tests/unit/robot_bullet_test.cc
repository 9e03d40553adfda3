// The Bullet twin: it holds still under gravity, tracks a 2 cm-per-step line within 0.5 mm,
// and its motor torques are the model's gravity torques (which also checks that the
// multibody's frames and mass distribution match the URDF).

#include <algorithm>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "sim_publisher/robot/bullet_robot.h"

namespace vpf::sim {
namespace {

constexpr double kPi = std::numbers::pi;

class Bullet : public testing::TestWithParam<std::string> {
 protected:
  RobotModel model_ = load_robot_model(robot_urdf_path(GetParam()));
  RobotPlacement placement_ = default_placement(GetParam());
  BulletRobot robot_{model_, placement_};

  Eigen::Vector3d gravity_in_base() const {
    return placement_.base_in_workbench.linear().transpose() * Eigen::Vector3d(0, 0, -9.81);
  }
};

TEST_P(Bullet, StartsAtHomeAtRest) {
  const JointState s = robot_.state();
  EXPECT_LT((s.position_rad - placement_.home_q).norm(), 1e-6);
  EXPECT_EQ(s.velocity_rad_s.norm(), 0.0);
}

TEST_P(Bullet, HoldsItsPoseUnderGravity) {
  const Eigen::Vector3d start = robot_.tcp_in_workbench().translation();
  for (int k = 0; k < 100; ++k) robot_.step(placement_.home_q);  // 3.2 s
  EXPECT_LT((robot_.tcp_in_workbench().translation() - start).norm(), 0.5e-3);
  EXPECT_NEAR(robot_.time_s(), 3.2, 1e-9);
}

TEST_P(Bullet, TorquesAreTheGravityTorquesAtRest) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    JointVector q = placement_.home_q;
    for (int i = 0; i < 3; ++i) q[i] += std::uniform_real_distribution<double>(-0.3, 0.3)(rng);
    robot_.reset(q);
    for (int k = 0; k < 3; ++k) robot_.step(q);
    const JointVector tau = robot_.state().torque_nm;
    const JointVector expected = gravity_holding_torques(model_, q, gravity_in_base());
    EXPECT_LT((tau - expected).norm(), 0.01 * expected.norm() + 1e-3)
        << "bullet " << tau.transpose() << "\nmodel  " << expected.transpose();
  }
  // Plausibility at home: the forearm hangs forward of A2, so A2 holds it back (negative
  // about +y for both makers) with a load of the robot's size.
  robot_.reset(placement_.home_q);
  robot_.step(placement_.home_q);
  const double a2_nm = robot_.state().torque_nm[1];
  EXPECT_LT(a2_nm, 0.0);
  if (GetParam() == "irb4600") {
    EXPECT_GT(-a2_nm, 200.0);
    EXPECT_LT(-a2_nm, 3000.0);
  } else {
    EXPECT_GT(-a2_nm, 10.0);
    EXPECT_LT(-a2_nm, 200.0);
  }
}

TEST_P(Bullet, TracksALineAtTwoCentimetresPerStep) {
  // 2 cm per 32 ms = 0.625 m/s along x across the bench, the camera facing the direction of
  // travel; started from rest, so the first step is also a velocity jump.
  const double y = 0.1;
  double x = -0.45;
  JointVector q = solve_tool_down(model_, placement_, x, y, 0.0, ik_seed_for(model_, placement_, x, y, 0.0)).q;
  robot_.reset(q);
  double worst_m = 0.0;
  for (; x < 0.45; x += 0.02) {
    const IkResult r = solve_tool_down(model_, placement_, x + 0.02, y, 0.0, q);
    ASSERT_TRUE(r.converged);
    q = r.q;
    robot_.step(q);
    const Eigen::Vector3d wanted = tcp_in_workbench(model_, placement_, q).translation();
    worst_m = std::max(worst_m, (robot_.tcp_in_workbench().translation() - wanted).norm());
    const JointState s = robot_.state();
    EXPECT_TRUE((s.mechanical_power_w().array() >= 0.0).all());
  }
  EXPECT_GT(robot_.state().mechanical_power_w().sum(), 0.0);  // moving against gravity / inertia
  EXPECT_LT(worst_m, 0.5e-3);
}

TEST_P(Bullet, RespectsAxisSpeedLimits) {
  JointVector far = placement_.home_q;
  far[0] += 1.0;  // 1 rad of A1 in one step: more than either robot can do in 32 ms
  robot_.step(far);
  const JointState s = robot_.state();
  const double a1_limit = model_.joints[0].max_velocity_rad_s;
  EXPECT_LE(std::abs(s.position_rad[0] - placement_.home_q[0]), a1_limit * 0.032 * 1.001);
  EXPECT_LE(std::abs(s.velocity_rad_s[0]), a1_limit * 1.001);
  for (int k = 0; k < 100; ++k) robot_.step(far);  // gets there eventually
  EXPECT_NEAR(robot_.state().position_rad[0], far[0], 1e-4);
}

TEST_P(Bullet, ResetTeleportsAndStops) {
  for (int k = 0; k < 5; ++k) robot_.step(placement_.home_q + JointVector::Constant(0.01 * k));
  JointVector q = placement_.home_q;
  q[2] += 0.2;
  robot_.reset(q);
  const JointState s = robot_.state();
  EXPECT_LT((s.position_rad - q).norm(), 1e-6);
  EXPECT_EQ(s.velocity_rad_s.norm(), 0.0);
  EXPECT_EQ(s.torque_nm.norm(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(BothRobots, Bullet, testing::Values("irb4600", "kr6r900"));

TEST(BulletConfig, RejectsNonsense) {
  const RobotModel model = load_robot_model(robot_urdf_path("kr6r900"));
  PhysicsConfig bad;
  bad.substeps = 0;
  EXPECT_THROW(BulletRobot(model, default_placement("kr6r900"), bad), std::invalid_argument);
}

}  // namespace
}  // namespace vpf::sim
