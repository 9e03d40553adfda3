// The motion limiter: every limit on its own, then a property test that no correction ever
// exceeds them, the TCP following its own corrections as a real robot does.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "robot_gateway/rsi/motion_limiter.h"

namespace vpf::gateway {
namespace {

constexpr double kTol = 1e-9;

// A TCP that follows the corrections exactly, and the limiter driving it.
struct Rig {
  explicit Rig(MotionLimits l, CartesianPose start = {0, 0, 500, 180, 0, 180}) : limiter(l) { frame.actual = start; }
  Correction step() {
    const Correction c = limiter.step(frame, t);
    frame.actual.x_mm += c.x_mm;
    frame.actual.y_mm += c.y_mm;
    frame.actual.a_deg += c.a_deg;
    t += limiter.limits().cycle_s;
    return c;
  }
  double speed_m_s(const Correction& c) const { return std::hypot(c.x_mm, c.y_mm) * 1e-3 / limiter.limits().cycle_s; }
  MotionLimiter limiter;
  RobotFrame frame;
  double t = 0;
};

MotionLimits no_watchdog() {
  MotionLimits l;
  l.watchdog_s = 1e9;
  return l;
}

// A controller that drops some corrections (late replies) and reports its set-point (RSol):
// once the commands have come to rest on the goal, the limiter takes the set-point back as
// where the TCP is and moves what was dropped, so the step still ends on its goal. Without
// RSol (a controller that reports only RIst) it cannot know and stops where the commands did.
TEST(MotionLimiter, CorrectionsTheControllerDroppedAreMovedOnceTheCommandsRest) {
  for (const bool reports_setpoint : {true, false}) {
    SCOPED_TRACE(reports_setpoint ? "with RSol" : "RIst only");
    Rig rig(no_watchdog(), {0, 0, 500, 0, 90, 0});
    ASSERT_TRUE(rig.limiter.set_target(0.02, 0.0, 0));  // 20 mm along +x
    for (int cycle = 0; cycle < 400; ++cycle) {
      if (reports_setpoint) rig.frame.setpoint = rig.frame.actual;
      const Correction c = rig.limiter.step(rig.frame, rig.t);
      rig.t += rig.limiter.limits().cycle_s;
      if (cycle % 7 == 3) continue;  // this reply came late: never applied
      rig.frame.actual.x_mm += c.x_mm;
      rig.frame.actual.y_mm += c.y_mm;
    }
    if (reports_setpoint) {
      EXPECT_NEAR(rig.frame.actual.x_mm, 20.0, 1e-6) << "the dropped corrections were moved too";
      EXPECT_NEAR(rig.limiter.measured_distance_to_goal_m(rig.frame.actual), 0.0, 1e-9);
    } else {
      EXPECT_LT(rig.frame.actual.x_mm, 19.0) << "short by what was dropped: nothing tells the limiter";
    }
    EXPECT_NEAR(rig.frame.actual.y_mm, 0.0, 1e-9);
  }
}

TEST(MotionLimiter, ValidatesLimits) {
  MotionLimits l;
  l.max_speed_m_s = 2.5;
  EXPECT_THROW(MotionLimiter{l}, std::invalid_argument);
  l = MotionLimits{};
  l.box.x_min_mm = l.box.x_max_mm;
  EXPECT_THROW(MotionLimiter{l}, std::invalid_argument);
  l = MotionLimits{};
  l.cycle_s = 0.012;
  l.max_speed_m_s = 2.0;
  EXPECT_NO_THROW(MotionLimiter{l});
}

TEST(MotionLimiter, RestsBeforeTheFirstActionAndRejectsNonFinite) {
  Rig rig(no_watchdog());
  EXPECT_FALSE(rig.limiter.set_target(std::nan(""), 0, 0));
  EXPECT_FALSE(rig.limiter.set_target(0, INFINITY, 0));
  for (int i = 0; i < 10; ++i) {
    const Correction c = rig.step();
    EXPECT_EQ(c.x_mm, 0);
    EXPECT_EQ(c.y_mm, 0);
  }
}

TEST(MotionLimiter, ReachesTheGoalUnderSpeedAndAccelLimitsHoldingZ) {
  Rig rig(no_watchdog());
  ASSERT_TRUE(rig.limiter.set_target(0.3, -0.1, 0));
  double peak = 0, previous = 0;
  for (int i = 0; i < 1000; ++i) {
    const Correction c = rig.step();
    EXPECT_EQ(c.z_mm, 0);
    EXPECT_EQ(c.a_deg, 0);
    EXPECT_EQ(c.b_deg, 0);
    EXPECT_EQ(c.c_deg, 0);
    const double v = rig.speed_m_s(c);
    EXPECT_LE(v, 0.25 + kTol);
    EXPECT_LE(std::abs(v - previous), 2.0 * 0.004 + kTol);
    EXPECT_LE(std::hypot(c.x_mm, c.y_mm), 0.25 * 0.004 * 1e3 + kTol);  // per-cycle clamp: 1 mm
    peak = std::max(peak, v);
    previous = v;
  }
  EXPECT_NEAR(peak, 0.25, 1e-6);  // it does cruise at the limit
  EXPECT_NEAR(rig.frame.actual.x_mm, 300, 1e-3);
  EXPECT_NEAR(rig.frame.actual.y_mm, -100, 1e-3);
  EXPECT_TRUE(rig.limiter.at_rest());
}

TEST(MotionLimiter, StaysInsideTheWorkspaceBoxAndBrakesBeforeIt) {
  MotionLimits l = no_watchdog();
  l.box = {-100, 100, -100, 100, 0, 1000};
  Rig rig(l);
  ASSERT_TRUE(rig.limiter.set_target(5.0, 0.02, 0));  // far beyond x_max
  double previous = 0;
  for (int i = 0; i < 2000; ++i) {
    const Correction c = rig.step();
    EXPECT_LE(rig.frame.actual.x_mm, 100 + kTol);
    EXPECT_LE(std::abs(rig.speed_m_s(c) - previous), 2.0 * 0.004 + kTol);  // no crash stop
    previous = rig.speed_m_s(c);
  }
  EXPECT_NEAR(rig.frame.actual.x_mm, 100, 1e-3);
  EXPECT_NEAR(rig.frame.actual.y_mm, 20, 1e-3);
}

TEST(MotionLimiter, LaggingTcpNeverPushedOutOfTheBox) {
  MotionLimits l = no_watchdog();
  l.box = {-100, 100, -100, 100, 0, 1000};
  MotionLimiter limiter(l);
  RobotFrame frame;
  frame.actual = {99.5, 0, 500, 0, 0, 0};  // the robot says it is nearly at the wall
  ASSERT_TRUE(limiter.set_target(1.0, 0, 0));
  for (int i = 0; i < 100; ++i) {
    const Correction c = limiter.step(frame, i * 0.004);  // and it does not move
    EXPECT_LE(frame.actual.x_mm + c.x_mm, 100 + kTol);
  }
}

TEST(MotionLimiter, WatchdogBringsItSmoothlyToRest) {
  MotionLimits l;
  l.watchdog_s = 0.2;
  Rig rig(l);
  ASSERT_TRUE(rig.limiter.set_target(10.0, 0, 0));  // never reached within the box margin
  double previous = 0;
  int moving_after_watchdog = 0;
  for (int i = 0; i < 400; ++i) {
    const Correction c = rig.step();
    const double v = rig.speed_m_s(c);
    EXPECT_LE(std::abs(v - previous), 2.0 * 0.004 + kTol);
    if (rig.t > 0.2 + 0.25 / (2.0 / std::sqrt(2.0)) + 0.01 && v > 0) ++moving_after_watchdog;  // stop time v/(a/sqrt 2)
    previous = v;
  }
  EXPECT_EQ(moving_after_watchdog, 0);
  EXPECT_TRUE(rig.limiter.at_rest());
  EXPECT_FALSE(rig.limiter.has_target());
  EXPECT_EQ(rig.limiter.watchdog_stops(), 1u);  // the gateway warns: the goal was not reached
}

// The default watchdog lets a step of the paper's size finish: 20 mm diagonal moves.
TEST(MotionLimiter, DefaultWatchdogLetsAStepOfTwentyMillimetresFinish) {
  Rig rig(MotionLimits{});
  ASSERT_TRUE(rig.limiter.set_target(0.02, -0.01, 0));
  rig.step();
  for (int i = 0; i < 250 && !rig.limiter.at_rest(); ++i) rig.step();
  EXPECT_EQ(rig.limiter.watchdog_stops(), 0u);
  EXPECT_NEAR(rig.frame.actual.x_mm, 20.0, 1e-6);
  EXPECT_NEAR(rig.frame.actual.y_mm, -10.0, 1e-6);
}

// A step counts as settled within a fraction of a millimetre while the TCP still creeps to
// its goal; the policy's next action then starts from that goal, so nothing is lost per step.
TEST(MotionLimiter, AnActionWhileStillMovingChainsFromTheLastGoal) {
  Rig rig(no_watchdog());
  for (int step = 0; step < 10; ++step) {
    ASSERT_TRUE(rig.limiter.set_target(0.015, 0, rig.t));
    rig.step();
    while (std::abs(rig.frame.actual.x_mm - 15.0 * (step + 1)) > 0.5) rig.step();  // "settled"
    ASSERT_FALSE(rig.limiter.at_rest());
  }
  for (int i = 0; i < 250 && !rig.limiter.at_rest(); ++i) rig.step();
  EXPECT_NEAR(rig.frame.actual.x_mm, 150.0, 1e-6);
}

TEST(MotionLimiter, ShutdownBringsItToRestAndRefusesNewTargets) {
  Rig rig(no_watchdog());
  ASSERT_TRUE(rig.limiter.set_target(1.0, 1.0, 0));
  for (int i = 0; i < 200; ++i) rig.step();
  ASSERT_GT(rig.limiter.velocity_m_s().norm(), 0.2);
  rig.limiter.begin_shutdown();
  EXPECT_FALSE(rig.limiter.set_target(0.1, 0, rig.t));
  double previous = rig.limiter.velocity_m_s().norm();
  for (int i = 0; i < 100; ++i) {
    const double v = rig.speed_m_s(rig.step());
    EXPECT_LE(previous - v, 2.0 * 0.004 + kTol);
    previous = v;
  }
  EXPECT_TRUE(rig.limiter.at_rest());
}

TEST(MotionLimiter, TurnsTheToolToItsGoalUnderRateAndAccelerationLimits) {
  MotionLimits l = no_watchdog();
  l.max_turn_deg_s = 90;
  l.max_turn_accel_deg_s2 = 720;
  Rig rig(l, {0, 0, 500, 10, 0, 180});
  ASSERT_TRUE(rig.limiter.set_target(0, 0, 0, 30));
  double rate = 0, peak = 0;
  for (int i = 0; i < 500; ++i) {
    const Correction c = rig.step();
    const double now = c.a_deg / l.cycle_s;
    EXPECT_LE(std::abs(now), 90 + kTol) << "cycle " << i;
    EXPECT_LE(std::abs(now - rate), 720 * l.cycle_s + kTol) << "cycle " << i;
    EXPECT_EQ(c.x_mm, 0);
    rate = now;
    peak = std::max(peak, now);
  }
  EXPECT_NEAR(rig.frame.actual.a_deg, 40.0, 1e-6);  // 10 + 30, no overshoot
  EXPECT_NEAR(peak, 90, 1e-6) << "30 degrees is far enough to reach the rate limit";
  EXPECT_TRUE(rig.limiter.at_rest());
  EXPECT_EQ(rig.limiter.turn_to_goal_deg(), 0);
  EXPECT_FALSE(rig.limiter.set_target(0, 0, rig.t, NAN));
}

TEST(MotionLimiter, TheTurnStopsAtTheEndOfTheARangeAndBrakesOnShutdown) {
  MotionLimits l = no_watchdog();
  l.a_min_deg = -10;
  l.a_max_deg = 10;
  Rig rig(l, {0, 0, 500, 0, 0, 180});
  ASSERT_TRUE(rig.limiter.set_target(0, 0, 0, 45));
  double highest = 0;
  for (int i = 0; i < 500; ++i) {
    rig.step();
    highest = std::max(highest, rig.frame.actual.a_deg);
  }
  EXPECT_LE(highest, 10 + 1e-6);
  EXPECT_NEAR(rig.frame.actual.a_deg, 10, 1e-6);
  // Turning the other way, then shut down mid-turn: it brakes within the acceleration limit.
  ASSERT_TRUE(rig.limiter.set_target(0, 0, rig.t, -20));
  for (int i = 0; i < 20; ++i) rig.step();
  ASSERT_LT(rig.limiter.turn_rate_deg_s(), -30);
  rig.limiter.begin_shutdown();
  double rate = rig.limiter.turn_rate_deg_s();
  for (int i = 0; i < 100; ++i) {
    const double now = rig.step().a_deg / l.cycle_s;
    EXPECT_LE(std::abs(now - rate), l.max_turn_accel_deg_s2 * l.cycle_s + kTol);
    rate = now;
  }
  EXPECT_TRUE(rig.limiter.at_rest());
  EXPECT_GE(rig.frame.actual.a_deg, -10 - 1e-6);
}

// Random limits, random actions at random times, sometimes a pause that trips the watchdog.
TEST(MotionLimiter, PropertyNoCorrectionEverExceedsTheLimits) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 40; ++trial) {
    MotionLimits l;
    l.max_speed_m_s = 0.05 + 1.95 * u(rng);
    l.max_accel_m_s2 = 0.5 + 10 * u(rng);
    l.cycle_s = trial % 2 ? 0.004 : 0.012;
    l.box = {-300, 300, -200, 200, 0, 1000};
    Rig rig(l, {300 * (2 * u(rng) - 1), 200 * (2 * u(rng) - 1), 500, 0, 0, 0});
    const double max_step_mm = l.max_speed_m_s * l.cycle_s * 1e3;
    Eigen::Vector2d previous = Eigen::Vector2d::Zero();
    for (int i = 0; i < 3000; ++i) {
      if (u(rng) < 0.02) rig.limiter.set_target(2 * u(rng) - 1, 2 * u(rng) - 1, rig.t);
      if (i == 1500) rig.limiter.begin_shutdown();
      const Correction c = rig.step();
      const Eigen::Vector2d v(c.x_mm * 1e-3 / l.cycle_s, c.y_mm * 1e-3 / l.cycle_s);
      ASSERT_LE(std::hypot(c.x_mm, c.y_mm), max_step_mm + kTol) << trial << " " << i;
      ASSERT_LE((v - previous).norm(), l.max_accel_m_s2 * l.cycle_s + 1e-7)
          << trial << " " << i << " dv " << (v - previous).transpose() << " x " << rig.frame.actual.x_mm << " y "
          << rig.frame.actual.y_mm;
      ASSERT_EQ(c.z_mm, 0);
      const CartesianPose& p = rig.frame.actual;
      ASSERT_TRUE(p.x_mm >= -300 - kTol && p.x_mm <= 300 + kTol && p.y_mm >= -200 - kTol && p.y_mm <= 200 + kTol)
          << trial << " " << i << " " << p.x_mm << " " << p.y_mm;
      previous = v;
    }
    EXPECT_TRUE(rig.limiter.at_rest()) << trial;
  }
}

}  // namespace
}  // namespace vpf::gateway
