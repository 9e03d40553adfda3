// Forward kinematics, Jacobian and IK of both robots, cross-checked against each other on
// random configurations; the tool-down pose convention; IK speed and continuity.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "sim_publisher/robot/kinematics.h"

namespace vpf::sim {
namespace {

constexpr double kPi = std::numbers::pi;

class Kinematics : public testing::TestWithParam<std::string> {
 protected:
  RobotModel model_ = load_robot_model(robot_urdf_path(GetParam()));
  std::mt19937 rng_{42};

  // Uniform within the limits, with A4/A6 kept to ±π (the solver follows the seed's turn).
  JointVector random_q() {
    JointVector q;
    for (int i = 0; i < kRobotDof; ++i) {
      const double lo = std::max(model_.joints[i].lower_rad, -kPi);
      const double hi = std::min(model_.joints[i].upper_rad, kPi);
      q[i] = std::uniform_real_distribution<double>(lo, hi)(rng_);
    }
    return q;
  }
};

TEST_P(Kinematics, ZeroPoseIsTheManufacturersZero) {
  // Both: forearm horizontal along +x, the tool pointing +x out of the flange.
  const Eigen::Isometry3d tcp = forward_kinematics(model_, JointVector::Zero());
  const Eigen::Vector3d expected = GetParam() == "irb4600"
                                       ? Eigen::Vector3d(0.175 + 1.270 + 0.135 + 0.10, 0, 0.495 + 1.095 + 0.175)
                                       : Eigen::Vector3d(0.025 + 0.455 + 0.420 + 0.080 + 0.10, 0, 0.400 + 0.035);
  EXPECT_TRUE(tcp.translation().isApprox(expected, 1e-12)) << tcp.translation().transpose();
  EXPECT_TRUE(tcp.linear().col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
}

TEST_P(Kinematics, JacobianMatchesFiniteDifferences) {
  constexpr double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = random_q();
    const Jacobian6 jac = geometric_jacobian(model_, q);
    for (int i = 0; i < kRobotDof; ++i) {
      JointVector qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Isometry3d tp = forward_kinematics(model_, qp);
      const Eigen::Isometry3d tm = forward_kinematics(model_, qm);
      const Eigen::Vector3d v = (tp.translation() - tm.translation()) / (2 * h);
      // ω from the rotation change, in the base frame: log(R(q+h)·R(q−h)ᵀ) / 2h.
      const Eigen::AngleAxisd d(tp.linear() * tm.linear().transpose());
      const Eigen::Vector3d w = d.angle() * d.axis() / (2 * h);
      EXPECT_LT((jac.col(i).head<3>() - v).norm(), 1e-6) << "joint " << i;
      EXPECT_LT((jac.col(i).tail<3>() - w).norm(), 1e-6) << "joint " << i;
    }
  }
}

TEST_P(Kinematics, IkRoundTripFromPerturbedSeed) {
  std::normal_distribution<double> noise(0.0, 0.05);
  int converged = 0;
  constexpr int kTrials = 300;
  for (int trial = 0; trial < kTrials; ++trial) {
    const JointVector q = random_q();
    const Eigen::Isometry3d target = forward_kinematics(model_, q);
    JointVector seed = q;
    for (int i = 0; i < kRobotDof; ++i) seed[i] += noise(rng_);
    const IkResult r = solve_ik(model_, target, seed);
    const Eigen::Isometry3d reached = forward_kinematics(model_, r.q);
    if (!r.converged) continue;  // near-singular draws; counted below
    ++converged;
    EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-5);
    EXPECT_LE(r.position_error_m, 1e-5);
    EXPECT_LE(r.orientation_error_rad, 1e-4);
    EXPECT_TRUE((r.q.array() >= model_.lower_limits_rad().array()).all());
    EXPECT_TRUE((r.q.array() <= model_.upper_limits_rad().array()).all());
  }
  // Random draws land next to wrist/elbow singularities or limits now and then.
  EXPECT_GE(converged, kTrials * 99 / 100);
}

TEST_P(Kinematics, WarmStartedIkIsContinuousAlongASpiral) {
  // The sim's use: 2 cm steps along a path, seeded with the previous step's answer, the camera
  // turning to face the direction of travel (more than one full turn, across yaw = ±π).
  const bool irb = GetParam() == "irb4600";
  const Eigen::Vector3d centre = irb ? Eigen::Vector3d(1.4, 0, 0.9) : Eigen::Vector3d(0.5, 0, 0.4);
  JointVector q;
  {
    const Eigen::Isometry3d start = tool_down_pose(centre.x() + 0.1, centre.y(), centre.z(), kPi / 2);
    JointVector guess = irb ? JointVector((JointVector() << 0, 0.3, 0.5, 0, 0.8, 0).finished())
                            : JointVector((JointVector() << 0, -1.3, 2.0, 0, 0.8, 0).finished());
    IkOptions loose;
    loose.max_iterations = 500;
    const IkResult r = solve_ik(model_, start, guess, loose);
    ASSERT_TRUE(r.converged);
    q = r.q;
    // The spiral winds A6 by ≈ 1.5 turns one way: start it on the other side of its range.
    ChainFrames frames;
    compute_chain_frames(model_, q, frames);
    const double a6_per_heading = (frames.joint[5].linear() * model_.joints[5].axis).z();
    q[5] = nearest_equivalent_angle(q[5], -a6_per_heading * 2.5);
  }
  // Out along the spiral and back, 1.5 turns of heading each way (A6 of the KR6 has ±350°).
  std::vector<Eigen::Isometry3d> targets;
  double angle = 0.0;
  for (double radius = 0.1; angle < 1.5 * kPi; radius += 0.001) {
    angle += 0.02 / radius;
    const double heading = angle + kPi / 2;  // tangent of the circle
    targets.push_back(tool_down_pose(centre.x() + radius * std::cos(angle), centre.y() + radius * std::sin(angle),
                                     centre.z(), heading));
  }
  for (int i = int(targets.size()) - 2; i >= 0; --i) targets.push_back(targets[i]);
  for (std::size_t step = 0; step < targets.size(); ++step) {
    const IkResult r = solve_ik(model_, targets[step], q);
    ASSERT_TRUE(r.converged) << "step " << step << " of " << targets.size() << ": " << r.position_error_m << " m, "
                             << r.orientation_error_rad << " rad after " << r.iterations << " iterations, q "
                             << r.q.transpose();
    // Continuity: a 2 cm, ≤ 11.5° move turns no joint by more than 20° (a flip would be ~180°).
    ASSERT_LT((r.q - q).cwiseAbs().maxCoeff(), 0.35) << "step " << step;
    q = r.q;
  }
}

INSTANTIATE_TEST_SUITE_P(BothRobots, Kinematics, testing::Values("irb4600", "kr6r900"));

TEST(ToolDownPose, FollowsTheCameraConvention) {
  for (double yaw : {0.0, 0.7, kPi / 2, -2.5, kPi}) {
    const Eigen::Isometry3d pose = tool_down_pose(0.1, -0.2, 0.3, yaw);
    const Eigen::Matrix3d r = pose.linear();
    EXPECT_TRUE(r.isUnitary(1e-12));
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    EXPECT_TRUE(r.col(2).isApprox(Eigen::Vector3d(0, 0, -1)));                            // looks down
    EXPECT_TRUE(r.col(0).isApprox(Eigen::Vector3d(std::sin(yaw), -std::cos(yaw), 0)));    // right
    EXPECT_TRUE((-r.col(1)).isApprox(Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0)));  // up
    EXPECT_NEAR(std::remainder(tool_yaw_rad(pose) - yaw, 2 * kPi), 0.0, 1e-12);
    EXPECT_TRUE(pose.translation().isApprox(Eigen::Vector3d(0.1, -0.2, 0.3)));
  }
}

TEST(NearestEquivalentAngle, PicksTheTurnClosestToTheReference) {
  EXPECT_NEAR(nearest_equivalent_angle(-3.1, 3.1), -3.1 + 2 * kPi, 1e-12);
  EXPECT_NEAR(nearest_equivalent_angle(0.5, 4 * kPi), 0.5 + 4 * kPi, 1e-12);
  EXPECT_NEAR(nearest_equivalent_angle(1.0, 1.2), 1.0, 1e-12);
  EXPECT_NEAR(nearest_equivalent_angle(3.0, -9.0), 3.0 - 4 * kPi, 1e-12);
}

}  // namespace
}  // namespace vpf::sim
