#pragma once
// The one place where the gateway's motion limits are enforced. An action ("move the TCP by
// dx, dy metres from where it is now") becomes, cycle by cycle, an RKorr correction in
// relative mode (mm per cycle) that obeys the speed limit, the acceleration limit, the
// workspace box and the per-cycle clamp; z, B and C are never corrected (z is held). An
// action may also turn the tool about z (A, degrees): a turn of its own with a rate limit, an
// acceleration limit and a range of A, braked like the translation (a camera heading that
// follows the path on the real arm).
// Before the first action, after the watchdog expires and after begin_shutdown() the target
// is dropped and the TCP decelerates to rest within the acceleration limit.

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "robot_gateway/rsi/kr6_cell.h"
#include "robot_gateway/rsi/rsi_message.h"

namespace vpf::gateway {

// Where the TCP may go, robot base frame, mm (what RIst reports).
struct WorkspaceBox {
  double x_min_mm = -1000, x_max_mm = 1000;
  double y_min_mm = -1000, y_max_mm = 1000;
  double z_min_mm = 0, z_max_mm = 2000;
};

// The defaults are the KR 6 cell's in settle mode (kr6_cell.h), as the shipped gateway.yaml.
struct MotionLimits {
  double max_speed_m_s = kKr6RsiSettle.max_speed_m_s;  // at most 2 m/s (the paper's robot speed)
  double max_accel_m_s2 = kKr6RsiSettle.max_accel_m_s2;
  double cycle_s = kKr6RsiSettle.rsi_cycle_s;  // RSI IPO_FAST; 0.012 (IPO) is also valid
  WorkspaceBox box;
  double watchdog_s = 0.5;  // no action for this long -> come to rest (> one step's travel)
  // The tool's turn about z (A). Rate and acceleration are safety defaults well below a
  // KR 6's wrist (A6 ~ 700 deg/s); the range is on A as commanded, continuous from the start.
  double max_turn_deg_s = kKr6RsiSettle.max_turn_deg_s;
  double max_turn_accel_deg_s2 = kKr6RsiSettle.max_turn_accel_deg_s2;
  double a_min_deg = -360, a_max_deg = 360;
};

// Throws std::invalid_argument naming the bad field: speed in (0, 2], accel > 0, cycle in
// [0.001, 0.1], box min < max on every axis, watchdog > 0, turn rate in (0, 720], turn
// accel > 0, a_min < a_max within [-360, 360], all finite.
void validate(const MotionLimits& limits);

// Where a move stands after a cycle: the commanded TCP (speed, distance and turn to the goal)
// and the measured one (RIst), which lags the commands by the servo and RSI's delay.
struct MoveProgress {
  double speed_m_s = 0;  // commanded
  double distance_to_goal_m = 0;
  double turn_to_goal_deg = 0;
  double measured_distance_to_goal_m = 0;
  double measured_turn_to_goal_deg = 0;
  bool has_target = false;
};

// When a step counts as done in settle mode (kr6_cell.h), in the gateway as in the sim.
struct SettleTolerances {
  double speed_m_s = kKr6RsiSettle.settle_speed_m_s;
  double distance_m = kKr6RsiSettle.settle_distance_m;
  double turn_deg = kKr6RsiSettle.settle_turn_deg;
};

// Settled: no target any more (watchdog, shutdown), or the commands are there and slow and
// the arm has arrived too (a frame grabbed before would show it still moving).
bool settled(const MoveProgress& progress, const SettleTolerances& tolerances);

class MotionLimiter {
 public:
  explicit MotionLimiter(const MotionLimits& limits);  // validates

  // An action: move by (dx, dy) metres from the last goal while the TCP is still moving to it,
  // else from the actual TCP (RIst) at rest, and turn A by da_deg likewise. The goals are
  // clamped into the workspace box and the A range. Returns false (and changes nothing) for
  // non-finite input.
  bool set_target(double dx_m, double dy_m, double now_s, double da_deg = 0);

  // One RSI cycle: the correction to send for `frame`. Allocation-free. Until the first
  // frame nothing is known about the TCP, so the first call only records it and moves
  // nothing unless a target is already pending.
  Correction step(const RobotFrame& frame, double now_s);

  // From now on no target is accepted and the TCP is brought to rest.
  void begin_shutdown();

  bool at_rest() const { return velocity_m_s_.isZero() && turn_rate_deg_s_ == 0; }
  bool has_target() const { return has_goal_ || pending_; }
  // How often the watchdog dropped a goal the TCP had not reached (a step cut short).
  std::uint64_t watchdog_stops() const { return watchdog_stops_; }
  Eigen::Vector2d velocity_m_s() const { return velocity_m_s_; }
  // How far the commanded TCP still is from the current goal; 0 without a goal.
  double distance_to_goal_m() const { return has_goal_ ? (goal_m_ - commanded_m_).norm() : 0.0; }
  // The same for the turn: |A goal - A commanded| in degrees (0 without a goal), and its rate.
  double turn_to_goal_deg() const { return has_goal_ ? std::abs(goal_a_deg_ - commanded_a_deg_) : 0.0; }
  double turn_rate_deg_s() const { return turn_rate_deg_s_; }
  // How far the measured TCP (RIst) is from the current goal, and its A from the goal's (0
  // without a goal): the arm lags its commands (servo lag, RSI's correction delay), so a
  // step has settled when it is there, not when the commands are.
  double measured_distance_to_goal_m(const CartesianPose& actual) const;
  double measured_turn_to_goal_deg(const CartesianPose& actual) const;
  MoveProgress progress(const CartesianPose& actual) const;
  // The goal the last action resolved to (workbench or base frame, metres; A in degrees).
  Eigen::Vector2d goal_m() const { return goal_m_; }
  double goal_a_deg() const { return goal_a_deg_; }
  const MotionLimits& limits() const { return limits_; }

 private:
  double axis_accel() const;
  Eigen::Vector2d desired_velocity(double now_s) const;
  Eigen::Vector2d keep_in_box(const Eigen::Vector2d& v, const Eigen::Vector2d& actual_m) const;
  double next_turn_rate(double now_s) const;
  void take_back_dropped_corrections(const RobotFrame& frame);
  static constexpr int kRestCyclesBeforeResync = 5;  // > RSI's 2-cycle correction delay
  int rest_cycles_ = kRestCyclesBeforeResync;        // nothing in flight yet

  MotionLimits limits_;
  Eigen::Vector2d velocity_m_s_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d commanded_m_ = Eigen::Vector2d::Zero();  // TCP x, y as commanded so far
  bool have_frame_ = false;
  Eigen::Vector2d pending_m_ = Eigen::Vector2d::Zero();  // action not yet resolved to a goal
  bool pending_ = false;
  Eigen::Vector2d goal_m_ = Eigen::Vector2d::Zero();
  bool has_goal_ = false;
  double pending_a_deg_ = 0, goal_a_deg_ = 0, commanded_a_deg_ = 0, turn_rate_deg_s_ = 0;
  double last_action_s_ = 0;
  bool shutting_down_ = false;
  std::uint64_t watchdog_stops_ = 0;
};

}  // namespace vpf::gateway
