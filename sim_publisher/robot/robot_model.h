#pragma once
// A 6-axis serial arm as constant data (Pinocchio style: the model never changes; functions
// in kinematics.h take it by const reference), loaded from a URDF.
//
// Frames: joint i's frame is the frame of the link it moves. At q = 0 it equals
// (frame of joint i−1) · origin; at q it is further rotated by q about `axis` (a unit vector
// in the joint's own frame). Joint 0's parent frame is the robot base (the URDF root link).

#include <array>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace vpf::sim {

constexpr int kRobotDof = 6;
using JointVector = Eigen::Matrix<double, kRobotDof, 1>;

// Mass properties of one rigid body, expressed in the frame of the link it belongs to.
struct LinkInertial {
  double mass_kg = 0.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();         // centre of mass, link frame
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();  // about the COM, link-frame axes
};

struct RobotJoint {
  std::string name;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // parent joint frame → this, q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // unit, in this joint's frame
  double lower_rad = 0.0;
  double upper_rad = 0.0;
  double max_velocity_rad_s = 0.0;
  double max_effort_nm = 0.0;
  // The body this joint moves, with every link fixed to it (flange, tool) lumped in.
  LinkInertial child_inertial;
};

struct RobotModel {
  std::string name;                // the URDF's robot name, e.g. "irb4600"
  std::string urdf_path;           // where it was loaded from (for messages)
  std::vector<RobotJoint> joints;  // exactly kRobotDof
  Eigen::Isometry3d joint6_to_flange = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d joint6_to_tcp = Eigen::Isometry3d::Identity();  // includes the tool
  LinkInertial base_inertial;  // the fixed base (unused by the dynamics; for the mass total)

  JointVector lower_limits_rad() const;
  JointVector upper_limits_rad() const;
  JointVector max_velocities_rad_s() const;
  JointVector max_efforts_nm() const;
  double total_mass_kg() const;  // base + moving links + tool
};

// Parses `urdf_path` and follows the chain from the root link to the link named "tcp".
// Fixed joints on the way are folded into the next revolute joint's origin (or into
// joint6_to_flange / joint6_to_tcp); links fixed to a moving link are lumped into its inertial.
// Throws std::runtime_error naming the file and the problem: file missing or unreadable, not a
// URDF, no "tcp" link, a joint on the chain that is neither fixed nor revolute, or not exactly
// six revolute joints. (urdfdom also prints its own parse diagnostics to stderr.)
RobotModel load_robot_model(const std::string& urdf_path);

// The URDF shipped for a robot name: "irb4600" (ABB IRB 4600-40/2.55) or "kr6r900" (KUKA
// KR 6 R900 sixx), in the data folder's robots/ (pipeline/data_paths.h). Throws std::runtime_error listing the valid
// names.
std::string robot_urdf_path(const std::string& robot_name);
const std::array<std::string, 2>& known_robot_names();

}  // namespace vpf::sim
