#include "robot_gateway/rsi/motion_limiter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vpf::gateway {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("MotionLimits: ") + what);
}

// The fastest speed from which braking by accel*dt per cycle (each cycle's displacement
// taken at that cycle's new speed) stops within `distance`: speeds v, v-a*dt, ..., v-m*a*dt
// with v in [m, m+1]*a*dt cover dt*((m+1)*v - a*dt*m*(m+1)/2). Exact in discrete time, so
// s(d - s(d)*dt) = s(d) - a*dt: a TCP on this profile can always keep to it.
double stoppable_speed(double distance_m, double accel, double dt) {
  if (!(distance_m > 0)) return 0;
  const double adt = accel * dt;
  double m = std::max(0.0, std::floor(std::sqrt(0.25 + 2.0 * distance_m / (adt * dt)) - 0.5));
  auto speed = [&](double k) { return distance_m / ((k + 1) * dt) + k * adt / 2; };
  for (int i = 0; i < 4; ++i) {  // floor() of a rounded root may be one off
    if (m > 0 && speed(m) < m * adt)
      m -= 1;
    else if (speed(m) > (m + 1) * adt)
      m += 1;
    else
      break;
  }
  return speed(m);
}

}  // namespace

void validate(const MotionLimits& l) {
  require(std::isfinite(l.max_speed_m_s) && l.max_speed_m_s > 0 && l.max_speed_m_s <= 2.0,
          "max_speed_m_s must be in (0, 2]");
  require(std::isfinite(l.max_accel_m_s2) && l.max_accel_m_s2 > 0, "max_accel_m_s2 must be > 0");
  require(std::isfinite(l.cycle_s) && l.cycle_s >= 0.001 && l.cycle_s <= 0.1, "cycle_s must be in [0.001, 0.1]");
  require(std::isfinite(l.watchdog_s) && l.watchdog_s > 0, "watchdog_s must be > 0");
  require(std::isfinite(l.max_turn_deg_s) && l.max_turn_deg_s > 0 && l.max_turn_deg_s <= 720,
          "max_turn_deg_s must be in (0, 720]");
  require(std::isfinite(l.max_turn_accel_deg_s2) && l.max_turn_accel_deg_s2 > 0, "max_turn_accel_deg_s2 must be > 0");
  require(std::isfinite(l.a_min_deg) && std::isfinite(l.a_max_deg) && l.a_min_deg < l.a_max_deg &&
              l.a_min_deg >= -360 && l.a_max_deg <= 360,
          "a_min_deg < a_max_deg within [-360, 360]");
  const WorkspaceBox& b = l.box;
  require(std::isfinite(b.x_min_mm) && std::isfinite(b.x_max_mm) && b.x_min_mm < b.x_max_mm, "box x_min_mm < x_max_mm");
  require(std::isfinite(b.y_min_mm) && std::isfinite(b.y_max_mm) && b.y_min_mm < b.y_max_mm, "box y_min_mm < y_max_mm");
  require(std::isfinite(b.z_min_mm) && std::isfinite(b.z_max_mm) && b.z_min_mm < b.z_max_mm, "box z_min_mm < z_max_mm");
}

MotionLimiter::MotionLimiter(const MotionLimits& limits) : limits_(limits) { validate(limits_); }

bool MotionLimiter::set_target(double dx_m, double dy_m, double now_s, double da_deg) {
  if (!std::isfinite(dx_m) || !std::isfinite(dy_m) || !std::isfinite(now_s) || !std::isfinite(da_deg) || shutting_down_)
    return false;
  pending_m_ = {dx_m, dy_m};
  pending_a_deg_ = da_deg;
  pending_ = true;
  last_action_s_ = now_s;
  return true;
}

void MotionLimiter::begin_shutdown() {
  shutting_down_ = true;
  pending_ = false;
  has_goal_ = false;
}

// Each axis gets accel/sqrt(2) so that the 2D change of velocity never exceeds the limit,
// and the problem splits into two 1D ones where the braking profile is exact.
double MotionLimiter::axis_accel() const { return limits_.max_accel_m_s2 / std::sqrt(2.0); }

Eigen::Vector2d MotionLimiter::desired_velocity(double now_s) const {
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  if (has_goal_ && !shutting_down_ && now_s - last_action_s_ <= limits_.watchdog_s) {
    const Eigen::Vector2d to_goal = goal_m_ - commanded_m_;
    const double distance = to_goal.norm();
    if (distance > 1e-9) {
      const double speed = std::min(limits_.max_speed_m_s, stoppable_speed(distance, axis_accel(), limits_.cycle_s));
      v = to_goal * (speed / distance);
    }
  }
  // Never faster toward a wall than allows stopping before it (from the commanded position;
  // the 1D profile keeps this reachable every cycle within the axis acceleration).
  const double lo[2] = {limits_.box.x_min_mm * 1e-3, limits_.box.y_min_mm * 1e-3};
  const double hi[2] = {limits_.box.x_max_mm * 1e-3, limits_.box.y_max_mm * 1e-3};
  for (int i = 0; i < 2; ++i) {
    v[i] = std::min(v[i], stoppable_speed(hi[i] - commanded_m_[i], axis_accel(), limits_.cycle_s));
    v[i] = std::max(v[i], -stoppable_speed(commanded_m_[i] - lo[i], axis_accel(), limits_.cycle_s));
  }
  return v;
}

// The turn rate for this cycle, degrees per second: toward the A goal as fast as the rate
// limit and stopping in time allow, never faster toward an end of the A range than allows
// stopping before it, within the angular acceleration (the translation's 1-D profile).
double MotionLimiter::next_turn_rate(double now_s) const {
  const double dt = limits_.cycle_s, accel = limits_.max_turn_accel_deg_s2;
  double w = 0;
  if (has_goal_ && !shutting_down_ && now_s - last_action_s_ <= limits_.watchdog_s) {
    const double to_goal = goal_a_deg_ - commanded_a_deg_;
    if (std::abs(to_goal) > 1e-9)
      w = std::copysign(std::min(limits_.max_turn_deg_s, stoppable_speed(std::abs(to_goal), accel, dt)), to_goal);
  }
  w = std::min(w, stoppable_speed(limits_.a_max_deg - commanded_a_deg_, accel, dt));
  w = std::max(w, -stoppable_speed(commanded_a_deg_ - limits_.a_min_deg, accel, dt));
  const double max_dw = accel * dt;
  w = std::clamp(w, turn_rate_deg_s_ - max_dw, turn_rate_deg_s_ + max_dw);
  return std::abs(w) < 1e-12 ? 0.0 : w;
}

// The hard stop: the step never takes the commanded or the actual TCP beyond a wall (nor
// further out when already outside). It only bites, breaking the acceleration limit in
// favour of the box, when the actual TCP lags behind or starts outside the box.
Eigen::Vector2d MotionLimiter::keep_in_box(const Eigen::Vector2d& v, const Eigen::Vector2d& actual_m) const {
  const double lo[2] = {limits_.box.x_min_mm * 1e-3, limits_.box.y_min_mm * 1e-3};
  const double hi[2] = {limits_.box.x_max_mm * 1e-3, limits_.box.y_max_mm * 1e-3};
  const double dt = limits_.cycle_s;
  Eigen::Vector2d out = v;
  for (int i = 0; i < 2; ++i) {
    const double room_up = std::min(hi[i] - commanded_m_[i], hi[i] - actual_m[i]);
    const double room_down = std::min(commanded_m_[i] - lo[i], actual_m[i] - lo[i]);
    out[i] = std::min(out[i], std::max(0.0, room_up) / dt);
    out[i] = std::max(out[i], -std::max(0.0, room_down) / dt);
  }
  return out;
}

double MotionLimiter::measured_distance_to_goal_m(const CartesianPose& actual) const {
  return has_goal_ ? (goal_m_ - Eigen::Vector2d(actual.x_mm * 1e-3, actual.y_mm * 1e-3)).norm() : 0.0;
}

double MotionLimiter::measured_turn_to_goal_deg(const CartesianPose& actual) const {
  return has_goal_ ? std::abs(std::remainder(goal_a_deg_ - actual.a_deg, 360.0)) : 0.0;
}

MoveProgress MotionLimiter::progress(const CartesianPose& actual) const {
  return {velocity_m_s_.norm(),
          distance_to_goal_m(),
          turn_to_goal_deg(),
          measured_distance_to_goal_m(actual),
          measured_turn_to_goal_deg(actual),
          has_target()};
}

bool settled(const MoveProgress& p, const SettleTolerances& t) {
  if (!p.has_target) return true;
  return p.distance_to_goal_m <= t.distance_m && p.speed_m_s <= t.speed_m_s && p.turn_to_goal_deg <= t.turn_deg &&
         p.measured_distance_to_goal_m <= t.distance_m && p.measured_turn_to_goal_deg <= t.turn_deg;
}

// At rest on a goal for kRestCyclesBeforeResync cycles, every correction sent has reached the
// controller's set-point (RSI delays them 2 cycles), so a set-point short of the commands is
// corrections the controller dropped (late replies). Taking the set-point as the commanded
// position lets the next cycles move the rest: a step then ends on its goal, as settle
// expects, instead of short by the dropped cycles. Without RSol nothing is known: no resync.
void MotionLimiter::take_back_dropped_corrections(const RobotFrame& frame) {
  const bool resting = velocity_m_s_.isZero() && turn_rate_deg_s_ == 0;
  rest_cycles_ = resting ? rest_cycles_ + 1 : 0;
  if (!has_goal_ || shutting_down_ || !frame.setpoint || rest_cycles_ < kRestCyclesBeforeResync) return;
  commanded_m_ = Eigen::Vector2d(frame.setpoint->x_mm * 1e-3, frame.setpoint->y_mm * 1e-3);
  commanded_a_deg_ += std::remainder(frame.setpoint->a_deg - commanded_a_deg_, 360.0);
  rest_cycles_ = 0;
}

Correction MotionLimiter::step(const RobotFrame& frame, double now_s) {
  const Eigen::Vector2d actual_m(frame.actual.x_mm * 1e-3, frame.actual.y_mm * 1e-3);
  if (!have_frame_) {
    commanded_m_ = actual_m;
    commanded_a_deg_ = frame.actual.a_deg;
    have_frame_ = true;
  }
  if (pending_ && !shutting_down_) {  // resolve the action against where the TCP is going
    // At rest, start from where the controller really has the TCP: corrections it dropped
    // (late replies are never applied) must not add up over the steps of an episode. That is
    // its set-point (RSol) where it reports one: the measured TCP (RIst) also lags it (servo),
    // and starting from RIst would lose that lag at every step.
    // Still on the way to the last goal (a step counts as settled within settle_distance, and
    // the policy answers at once): chain from that goal, or every step loses its last bit.
    // Just come to rest, the last corrections are still on their way to RSol (RSI delays
    // them): until they have arrived the commanded position is the one to start from.
    const CartesianPose& controller = frame.setpoint ? *frame.setpoint : frame.actual;
    const bool resync = rest_cycles_ >= kRestCyclesBeforeResync;
    Eigen::Vector2d from_m = commanded_m_;
    if (velocity_m_s_.isZero()) {
      if (resync) commanded_m_ = Eigen::Vector2d(controller.x_mm * 1e-3, controller.y_mm * 1e-3);
      from_m = commanded_m_;
    } else if (has_goal_) {
      from_m = goal_m_;
    }
    const Eigen::Vector2d goal = from_m + pending_m_;
    // The turn likewise; A stays continuous (the actual angle is taken modulo 360 to the
    // commanded one, so a controller reporting -179 after +181 is the same place).
    double from_a = commanded_a_deg_;
    if (turn_rate_deg_s_ == 0 && resync)
      from_a = commanded_a_deg_ += std::remainder(controller.a_deg - commanded_a_deg_, 360.0);
    else if (turn_rate_deg_s_ == 0)
      from_a = commanded_a_deg_;
    else if (has_goal_)
      from_a = goal_a_deg_;
    goal_a_deg_ = std::clamp(from_a + pending_a_deg_, limits_.a_min_deg, limits_.a_max_deg);
    goal_m_ = {std::clamp(goal.x(), limits_.box.x_min_mm * 1e-3, limits_.box.x_max_mm * 1e-3),
               std::clamp(goal.y(), limits_.box.y_min_mm * 1e-3, limits_.box.y_max_mm * 1e-3)};
    has_goal_ = true;
    pending_ = false;
  }
  if (has_goal_ && now_s - last_action_s_ > limits_.watchdog_s) {  // watchdog
    has_goal_ = false;
    if ((goal_m_ - commanded_m_).norm() > 1e-9) ++watchdog_stops_;
  }
  take_back_dropped_corrections(frame);

  // 1. acceleration limit, per axis (see axis_accel)
  const double max_dv = axis_accel() * limits_.cycle_s;
  const Eigen::Vector2d dv = (desired_velocity(now_s) - velocity_m_s_).cwiseMax(-max_dv).cwiseMin(max_dv);
  Eigen::Vector2d v = velocity_m_s_ + dv;
  if (v.norm() < 1e-12) v.setZero();
  // 2. speed limit, which is also the per-cycle clamp |step| <= max_speed * cycle. Scaling
  //    onto the speed ball never moves v further from the previous velocity.
  if (v.norm() > limits_.max_speed_m_s) v *= limits_.max_speed_m_s / v.norm();
  // 3. the workspace hard stop
  v = keep_in_box(v, actual_m);
  velocity_m_s_ = v;
  const Eigen::Vector2d step_m = v * limits_.cycle_s;
  commanded_m_ += step_m;
  turn_rate_deg_s_ = next_turn_rate(now_s);
  const double turn_deg = turn_rate_deg_s_ * limits_.cycle_s;
  commanded_a_deg_ += turn_deg;
  Correction c;
  c.x_mm = step_m.x() * 1e3;
  c.y_mm = step_m.y() * 1e3;
  c.a_deg = turn_deg;
  return c;  // z, B, C stay 0: z is held, the tool stays pointing down
}

}  // namespace vpf::gateway
