#include "sim_publisher/robot/kinematics.h"

#include <cmath>
#include <numbers>

#include "pipeline/demand.h"

namespace vpf::sim {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

// [p_target − p; log(R_target·Rᵀ)]: the twist (base frame) that carries the TCP to the target.
Vector6 pose_error(const Eigen::Isometry3d& target, const Eigen::Isometry3d& tcp) {
  Vector6 e;
  e.head<3>() = target.translation() - tcp.translation();
  const Eigen::AngleAxisd rot(target.linear() * tcp.linear().transpose());
  e.tail<3>() = rot.angle() * rot.axis();
  return e;
}

bool within_tolerance(const Vector6& e, const IkOptions& options) {
  return e.head<3>().norm() <= options.position_tolerance_m && e.tail<3>().norm() <= options.orientation_tolerance_rad;
}

// One damped least-squares step dq = Jᵀ(J Jᵀ + λ²I)⁻¹ e, with the columns in `frozen` removed.
JointVector dls_step(Jacobian6 jac, const Vector6& e, double lambda, const std::array<bool, kRobotDof>& frozen) {
  for (int i = 0; i < kRobotDof; ++i)
    if (frozen[i]) jac.col(i).setZero();
  Matrix6 a = jac * jac.transpose();
  a.diagonal().array() += lambda * lambda;
  return jac.transpose() * a.llt().solve(e);
}

}  // namespace

void compute_chain_frames(const RobotModel& model, const JointVector& q, ChainFrames& out) {
  VPF_DEMAND(model.joints.size() == kRobotDof, "the kinematics are written for six joints");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kRobotDof; ++i) {
    const RobotJoint& joint = model.joints[i];
    t = t * joint.origin;
    t.linear() = t.linear() * Eigen::AngleAxisd(q[i], joint.axis).toRotationMatrix();
    out.joint[i] = t;
  }
  out.tcp = t * model.joint6_to_tcp;
}

Eigen::Isometry3d forward_kinematics(const RobotModel& model, const JointVector& q) {
  ChainFrames frames;
  compute_chain_frames(model, q, frames);
  return frames.tcp;
}

Jacobian6 geometric_jacobian(const ChainFrames& frames, const RobotModel& model) {
  Jacobian6 jac;
  const Eigen::Vector3d p_tcp = frames.tcp.translation();
  for (int i = 0; i < kRobotDof; ++i) {
    const Eigen::Vector3d z = frames.joint[i].linear() * model.joints[i].axis;
    jac.col(i).head<3>() = z.cross(p_tcp - frames.joint[i].translation());
    jac.col(i).tail<3>() = z;
  }
  return jac;
}

Jacobian6 geometric_jacobian(const RobotModel& model, const JointVector& q) {
  ChainFrames frames;
  compute_chain_frames(model, q, frames);
  return geometric_jacobian(frames, model);
}

JointVector clamp_to_limits(const RobotModel& model, const JointVector& q) {
  return q.cwiseMax(model.lower_limits_rad()).cwiseMin(model.upper_limits_rad());
}

IkResult solve_ik(const RobotModel& model, const Eigen::Isometry3d& target, const JointVector& q_seed,
                  const IkOptions& options) {
  VPF_DEMAND(model.joints.size() == kRobotDof, "the kinematics are written for six joints");
  const JointVector lower = model.lower_limits_rad();
  const JointVector upper = model.upper_limits_rad();
  IkResult result;
  result.q = q_seed.cwiseMax(lower).cwiseMin(upper);
  ChainFrames frames;
  compute_chain_frames(model, result.q, frames);
  Vector6 e = pose_error(target, frames.tcp);
  double cost = e.squaredNorm();
  double lambda = options.damping;
  constexpr double kMinLambda = 1e-9;
  constexpr double kMaxLambda = 1e3;  // beyond this the solver is stuck in a local minimum

  result.converged = within_tolerance(e, options);
  while (!result.converged && result.iterations < options.max_iterations && lambda < kMaxLambda) {
    ++result.iterations;
    const Jacobian6 jac = geometric_jacobian(frames, model);
    std::array<bool, kRobotDof> frozen{};
    JointVector dq = dls_step(jac, e, lambda, frozen);
    // Joints already on a limit and pushed further out: solve again without them.
    bool any_frozen = false;
    for (int i = 0; i < kRobotDof; ++i) {
      frozen[i] = (result.q[i] <= lower[i] && dq[i] < 0) || (result.q[i] >= upper[i] && dq[i] > 0);
      any_frozen = any_frozen || frozen[i];
    }
    if (any_frozen) dq = dls_step(jac, e, lambda, frozen);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > options.max_step_rad) dq *= options.max_step_rad / largest;

    const JointVector q_try = (result.q + dq).cwiseMax(lower).cwiseMin(upper);
    ChainFrames frames_try;
    compute_chain_frames(model, q_try, frames_try);
    const Vector6 e_try = pose_error(target, frames_try.tcp);
    const double cost_try = e_try.squaredNorm();
    if (cost_try < cost) {  // accept: trust the linear model more
      result.q = q_try;
      frames = frames_try;
      e = e_try;
      cost = cost_try;
      lambda = std::max(lambda * 0.3, kMinLambda);
      result.converged = within_tolerance(e, options);
    } else {  // reject: lean towards gradient descent
      lambda = std::max(lambda, 1e-4) * 5.0;
    }
  }
  result.position_error_m = e.head<3>().norm();
  result.orientation_error_rad = e.tail<3>().norm();
  return result;
}

Eigen::Isometry3d tool_down_pose(double x_m, double y_m, double z_m, double yaw_rad) {
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(s, -c, 0.0);   // image right
  r.col(1) = Eigen::Vector3d(-c, -s, 0.0);  // image down
  r.col(2) = Eigen::Vector3d(0.0, 0.0, -1.0);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r;
  pose.translation() = Eigen::Vector3d(x_m, y_m, z_m);
  return pose;
}

double tool_yaw_rad(const Eigen::Isometry3d& tcp) {
  const Eigen::Vector3d image_up = -tcp.linear().col(1);
  return std::atan2(image_up.y(), image_up.x());
}

double nearest_equivalent_angle(double angle_rad, double reference_rad) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  return angle_rad + kTwoPi * std::round((reference_rad - angle_rad) / kTwoPi);
}

JointVector gravity_holding_torques(const RobotModel& model, const JointVector& q,
                                    const Eigen::Vector3d& gravity_base_m_s2) {
  ChainFrames frames;
  compute_chain_frames(model, q, frames);
  std::array<Eigen::Vector3d, kRobotDof> com;
  for (int j = 0; j < kRobotDof; ++j) com[j] = frames.joint[j] * model.joints[j].child_inertial.com_m;
  JointVector tau = JointVector::Zero();
  for (int i = 0; i < kRobotDof; ++i) {
    const Eigen::Vector3d z = frames.joint[i].linear() * model.joints[i].axis;
    const Eigen::Vector3d p = frames.joint[i].translation();
    for (int j = i; j < kRobotDof; ++j) {
      const Eigen::Vector3d weight = model.joints[j].child_inertial.mass_kg * gravity_base_m_s2;
      tau[i] -= z.dot((com[j] - p).cross(weight));  // the motor cancels gravity's moment
    }
  }
  return tau;
}

}  // namespace vpf::sim
