#include "sim_publisher/env/cell_motion.h"

#include <cmath>

namespace vpf::sim {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;
// The sim has no workspace box of its own (the robot's reach is checked by IK): the
// limiter's box is far outside any bench.
constexpr double kNoBox_mm = 1e5;

double or_most(double value, double most) { return value > 0 ? value : most; }

}  // namespace

CellMotionParams cell_motion_params(const RealismProfile& r) {
  CellMotionParams p;
  gateway::MotionLimits& l = p.limits;
  l.cycle_s = r.rsi_cycle_s;
  // A limit of 0 in a profile is "none": the most the gateway accepts (2 m/s, 720 deg/s)
  // and accelerations no step notices.
  l.max_speed_m_s = or_most(r.max_speed_m_s, 2.0);
  l.max_accel_m_s2 = or_most(r.max_accel_m_s2, 1000.0);
  l.max_turn_deg_s = or_most(r.max_turn_deg_s, 720.0);
  l.max_turn_accel_deg_s2 = or_most(r.max_turn_accel_deg_s2, 1e6);
  l.box = {-kNoBox_mm, kNoBox_mm, -kNoBox_mm, kNoBox_mm, -kNoBox_mm, kNoBox_mm};
  p.arm = {r.rsi_cycle_s, r.servo_tau_s, static_cast<int>(r.correction_delay_cycles)};
  p.settle = {r.settle_speed_m_s, r.settle_distance_m, r.settle_turn_deg};
  return p;
}

CellMotion::CellMotion(const CellMotionParams& params) : params_(params), limiter_(params.limits), arm_(params.arm) {}

void CellMotion::reset(const PlanarPose& pose) {
  limiter_ = gateway::MotionLimiter(params_.limits);
  yaw0_rad_ = pose.yaw_rad;
  arm_.reset({pose.x_m * 1e3, pose.y_m * 1e3, 0, 0, 0, 0});
  cycle();  // the limiter's first frame: it learns where the TCP is
  time_s_ = 0;
}

void CellMotion::command(const Eigen::Vector2d& step_m, double turn_rad) {
  limiter_.set_target(step_m.x(), step_m.y(), time_s_, turn_rad * kDegPerRad);
}

void CellMotion::cycle() {
  arm_.advance();
  frame_.actual = arm_.measured();
  frame_.setpoint = arm_.setpoint();
  arm_.correct(limiter_.step(frame_, time_s_));
  time_s_ += params_.limits.cycle_s;
}

bool CellMotion::settled() const { return gateway::settled(limiter_.progress(arm_.measured()), params_.settle); }

PlanarPose CellMotion::to_pose(const gateway::CartesianPose& p) const {
  return {p.x_mm * 1e-3, p.y_mm * 1e-3, yaw0_rad_ + p.a_deg / kDegPerRad};
}

PlanarPose CellMotion::measured() const { return to_pose(arm_.measured()); }

PlanarPose CellMotion::goal() const {
  const Eigen::Vector2d g = limiter_.goal_m();
  return {g.x(), g.y(), yaw0_rad_ + limiter_.goal_a_deg() / kDegPerRad};
}

}  // namespace vpf::sim
