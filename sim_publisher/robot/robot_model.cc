#include "sim_publisher/robot/robot_model.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <urdf_parser/urdf_parser.h>

#include "pipeline/data_paths.h"

namespace vpf::sim {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw std::runtime_error("robot model '" + path + "': " + problem);
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const urdf::Rotation& r = pose.rotation;
  out.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  out.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return out;
}

// Mass, first moment and inertia about the body frame's origin: parts add up linearly here,
// and the COM-centred inertia is recovered once at the end.
struct MassAccumulator {
  double mass_kg = 0.0;
  Eigen::Vector3d moment_kgm = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_origin_kgm2 = Eigen::Matrix3d::Zero();

  void add(const Eigen::Isometry3d& body_from_inertial, const urdf::Inertial& in) {
    Eigen::Matrix3d inertia;
    inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Matrix3d& r = body_from_inertial.linear();
    const Eigen::Vector3d c = body_from_inertial.translation();
    mass_kg += in.mass;
    moment_kgm += in.mass * c;
    inertia_origin_kgm2 +=
        r * inertia * r.transpose() + in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }

  LinkInertial result() const {
    LinkInertial out;
    out.mass_kg = mass_kg;
    if (mass_kg <= 0.0) return out;
    out.com_m = moment_kgm / mass_kg;
    const Eigen::Vector3d& c = out.com_m;
    out.inertia_kgm2 =
        inertia_origin_kgm2 - mass_kg * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    return out;
  }
};

// Adds `link` and every link hanging off it through fixed joints: they move as one body.
void lump_fixed_subtree(const urdf::Link& link, const Eigen::Isometry3d& body_from_link, MassAccumulator& acc) {
  if (link.inertial) acc.add(body_from_link * to_isometry(link.inertial->origin), *link.inertial);
  for (std::size_t i = 0; i < link.child_joints.size(); ++i) {
    const urdf::Joint& joint = *link.child_joints[i];
    if (joint.type != urdf::Joint::FIXED) continue;
    lump_fixed_subtree(*link.child_links[i], body_from_link * to_isometry(joint.parent_to_joint_origin_transform), acc);
  }
}

LinkInertial lumped_inertial(const urdf::Link& body_link) {
  MassAccumulator acc;
  lump_fixed_subtree(body_link, Eigen::Isometry3d::Identity(), acc);
  return acc.result();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot open the file (missing or unreadable)");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void check_limits(const std::string& path, const urdf::Joint& joint) {
  const auto& lim = joint.limits;
  if (!lim) fail(path, "revolute joint '" + joint.name + "' has no <limit>");
  if (!(lim->lower < lim->upper)) fail(path, "joint '" + joint.name + "': lower limit must be below the upper limit");
  if (!(lim->velocity > 0.0) || !(lim->effort > 0.0))
    fail(path, "joint '" + joint.name + "': velocity and effort limits must be > 0");
}

}  // namespace

RobotModel load_robot_model(const std::string& urdf_path) {
  const std::string xml = read_file(urdf_path);
  urdf::ModelInterfaceSharedPtr urdf;
  try {
    urdf = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    fail(urdf_path, std::string("not a valid URDF: ") + e.what());
  }
  if (!urdf) fail(urdf_path, "not a valid URDF (urdfdom's reason is printed above)");
  urdf::LinkConstSharedPtr tcp = urdf->getLink("tcp");
  if (!tcp) fail(urdf_path, "no link named 'tcp' (the tool centre point)");

  // Joints from the root down to the tcp.
  std::vector<urdf::JointConstSharedPtr> chain;
  for (urdf::LinkConstSharedPtr link = tcp; link->parent_joint; link = link->getParent())
    chain.push_back(link->parent_joint);
  std::reverse(chain.begin(), chain.end());

  RobotModel model;
  model.name = urdf->getName();
  model.urdf_path = urdf_path;
  model.base_inertial = lumped_inertial(*urdf->getRoot());
  Eigen::Isometry3d since_last_joint = Eigen::Isometry3d::Identity();
  bool flange_seen = false;
  for (const auto& joint : chain) {
    const Eigen::Isometry3d origin = to_isometry(joint->parent_to_joint_origin_transform);
    if (joint->type == urdf::Joint::FIXED) {
      since_last_joint = since_last_joint * origin;
      if (joint->child_link_name == "flange" && model.joints.size() == kRobotDof) {
        model.joint6_to_flange = since_last_joint;
        flange_seen = true;
      }
      continue;
    }
    if (joint->type != urdf::Joint::REVOLUTE)
      fail(urdf_path, "joint '" + joint->name + "' on the chain to 'tcp' is neither revolute nor fixed");
    check_limits(urdf_path, *joint);
    RobotJoint out;
    out.name = joint->name;
    out.origin = since_last_joint * origin;
    out.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
    if (out.axis.norm() < 1e-9) fail(urdf_path, "joint '" + joint->name + "' has a zero axis");
    out.axis.normalize();
    out.lower_rad = joint->limits->lower;
    out.upper_rad = joint->limits->upper;
    out.max_velocity_rad_s = joint->limits->velocity;
    out.max_effort_nm = joint->limits->effort;
    out.child_inertial = lumped_inertial(*urdf->getLink(joint->child_link_name));
    model.joints.push_back(out);
    since_last_joint = Eigen::Isometry3d::Identity();
  }
  if (model.joints.size() != kRobotDof)
    fail(urdf_path,
         "expected 6 revolute joints between the root and 'tcp', found " + std::to_string(model.joints.size()));
  model.joint6_to_tcp = since_last_joint;
  if (!flange_seen) model.joint6_to_flange = Eigen::Isometry3d::Identity();
  return model;
}

namespace {
template <typename Get>
JointVector collect(const RobotModel& model, Get get) {
  JointVector out;
  for (int i = 0; i < kRobotDof; ++i) out[i] = get(model.joints.at(i));
  return out;
}
}  // namespace

JointVector RobotModel::lower_limits_rad() const {
  return collect(*this, [](const RobotJoint& j) { return j.lower_rad; });
}
JointVector RobotModel::upper_limits_rad() const {
  return collect(*this, [](const RobotJoint& j) { return j.upper_rad; });
}
JointVector RobotModel::max_velocities_rad_s() const {
  return collect(*this, [](const RobotJoint& j) { return j.max_velocity_rad_s; });
}
JointVector RobotModel::max_efforts_nm() const {
  return collect(*this, [](const RobotJoint& j) { return j.max_effort_nm; });
}

double RobotModel::total_mass_kg() const {
  double sum = base_inertial.mass_kg;
  for (const RobotJoint& j : joints) sum += j.child_inertial.mass_kg;
  return sum;
}

const std::array<std::string, 2>& known_robot_names() {
  static const std::array<std::string, 2> names = {"irb4600", "kr6r900"};
  return names;
}

std::string robot_urdf_path(const std::string& robot_name) {
  const auto& names = known_robot_names();
  if (std::find(names.begin(), names.end(), robot_name) == names.end())
    throw std::runtime_error("unknown robot '" + robot_name + "'; valid names: irb4600, kr6r900");
  return data_file("robots/" + robot_name + ".urdf");
}

}  // namespace vpf::sim
