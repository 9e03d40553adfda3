// URDF → RobotModel: the shipped robots load with their datasheet figures, and broken files
// fail with one message that names the file.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "sim_publisher/robot/robot_model.h"

namespace vpf::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// Expects load_robot_model(path) to throw a runtime_error whose message names the file and
// contains `problem`.
void expect_load_error(const std::string& path, const std::string& problem) {
  try {
    load_robot_model(path);
    FAIL() << "no exception for " << path;
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(problem), std::string::npos) << what;
  }
}

// A URDF with `revolute` revolute joints in a chain ending at link "tcp".
std::string chain_urdf(int revolute, bool with_tcp = true) {
  std::string xml = "<robot name=\"toy\"><link name=\"l0\"/>";
  for (int i = 1; i <= revolute; ++i) {
    xml += "<link name=\"l" + std::to_string(i) + "\"/>";
    xml += "<joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"l" + std::to_string(i - 1) +
           "\"/><child link=\"l" + std::to_string(i) +
           "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint>";
  }
  if (with_tcp)
    xml += "<link name=\"tcp\"/><joint name=\"tool\" type=\"fixed\"><parent link=\"l" + std::to_string(revolute) +
           "\"/><child link=\"tcp\"/></joint>";
  return xml + "</robot>";
}

TEST(RobotModel, Irb4600MatchesDatasheet) {
  const RobotModel m = load_robot_model(robot_urdf_path("irb4600"));
  EXPECT_EQ(m.name, "irb4600");
  ASSERT_EQ(m.joints.size(), 6u);
  EXPECT_NEAR(m.joints[1].origin.translation().x(), 0.175, 1e-12);
  EXPECT_NEAR(m.joints[1].origin.translation().z(), 0.495, 1e-12);
  EXPECT_NEAR(m.joints[2].origin.translation().z(), 1.095, 1e-12);
  EXPECT_NEAR(m.joints[4].origin.translation().x(), 1.270, 1e-12);
  EXPECT_NEAR(m.joints[1].lower_rad, -90 * kDeg, 1e-4);
  EXPECT_NEAR(m.joints[1].upper_rad, 150 * kDeg, 1e-4);
  EXPECT_NEAR(m.joints[5].upper_rad, 400 * kDeg, 1e-4);
  EXPECT_NEAR(m.joints[0].max_velocity_rad_s, 175 * kDeg, 1e-3);
  EXPECT_NEAR(m.total_mass_kg(), 435.0 + 0.4, 1.0);  // robot + camera/pen tool
  // The tool: 0.10 m along the flange's z axis.
  const Eigen::Isometry3d flange_to_tcp = m.joint6_to_flange.inverse() * m.joint6_to_tcp;
  EXPECT_TRUE(flange_to_tcp.translation().isApprox(Eigen::Vector3d(0, 0, 0.10), 1e-12));
}

TEST(RobotModel, Kr6r900MatchesDatasheet) {
  const RobotModel m = load_robot_model(robot_urdf_path("kr6r900"));
  EXPECT_EQ(m.name, "kr6r900");
  ASSERT_EQ(m.joints.size(), 6u);
  EXPECT_NEAR(m.joints[1].origin.translation().x(), 0.025, 1e-12);
  EXPECT_NEAR(m.joints[1].origin.translation().z(), 0.400, 1e-12);
  EXPECT_NEAR(m.joints[2].origin.translation().x(), 0.455, 1e-12);
  EXPECT_NEAR(m.joints[4].origin.translation().x(), 0.420, 1e-12);
  EXPECT_NEAR(m.joints[1].lower_rad, -190 * kDeg, 1e-4);
  EXPECT_NEAR(m.joints[2].upper_rad, 156 * kDeg, 1e-4);
  EXPECT_NEAR(m.joints[5].max_velocity_rad_s, 615 * kDeg, 1e-3);
  EXPECT_NEAR(m.total_mass_kg(), 52.0 + 0.4, 0.5);
  EXPECT_DOUBLE_EQ(m.joints[0].axis.z(), -1.0);  // KUKA: A1 positive = clockwise from above
}

TEST(RobotModel, FixedToolMassIsLumpedIntoLink6) {
  const RobotModel m = load_robot_model(robot_urdf_path("kr6r900"));
  const LinkInertial& link6 = m.joints[5].child_inertial;
  EXPECT_NEAR(link6.mass_kg, 0.5 + 0.4, 1e-12);
  // Tool COM 0.05 m out along the flange axis (= link_6 x): (0.5·−0.008 + 0.4·0.05) / 0.9.
  EXPECT_NEAR(link6.com_m.x(), (0.5 * -0.008 + 0.4 * 0.05) / 0.9, 1e-12);
  EXPECT_TRUE(link6.inertia_kgm2.isApprox(link6.inertia_kgm2.transpose()));
  EXPECT_GT(link6.inertia_kgm2.determinant(), 0.0);
}

TEST(RobotModel, UnknownRobotNameListsTheValidOnes) {
  try {
    robot_urdf_path("ur5");
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("ur5"), std::string::npos);
    EXPECT_NE(what.find("irb4600"), std::string::npos);
    EXPECT_NE(what.find("kr6r900"), std::string::npos);
  }
}

TEST(RobotModel, MissingFileNamesTheFile) {
  expect_load_error(testing::TempDir() + "/no_such_robot.urdf", "cannot open");
}

TEST(RobotModel, GarbageXmlNamesTheFile) {
  expect_load_error(write_temp("garbage.urdf", "this is <not> a robot"), "not a valid URDF");
}

TEST(RobotModel, MissingTcpLinkNamesTheFile) {
  expect_load_error(write_temp("no_tcp.urdf", chain_urdf(6, false)), "no link named 'tcp'");
}

TEST(RobotModel, WrongJointCountNamesTheFile) { expect_load_error(write_temp("five.urdf", chain_urdf(5)), "found 5"); }

TEST(RobotModel, PrismaticJointIsRejected) {
  std::string xml = chain_urdf(6);
  const auto at = xml.find("type=\"revolute\"");
  xml.replace(at, 15, "type=\"prismatic\"");
  expect_load_error(write_temp("prismatic.urdf", xml), "neither revolute nor fixed");
}

TEST(RobotModel, MinimalChainLoads) {
  const RobotModel m = load_robot_model(write_temp("toy.urdf", chain_urdf(6)));
  EXPECT_EQ(m.joints.size(), 6u);
  EXPECT_EQ(m.joints[3].name, "j4");
}

}  // namespace
}  // namespace vpf::sim
