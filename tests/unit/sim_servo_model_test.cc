// The realism servo: trapezoid set-point (acceleration and speed bounds, braking onto the
// goal, carry-over across control steps) and the first-order lag, against hand values.
#include "sim_publisher/env/servo_model.h"

#include <cmath>

#include <gtest/gtest.h>

namespace vpf::sim {
namespace {

ServoParams kr6_like() { return ServoParams{0.004, 2.0, 10.0, 0.0, 0.0}; }

TEST(ServoModel, AcceleratesAtTheLimitFromRest) {
  // a dt = 0.04 m/s per cycle; cycle k moves at 0.04 k m/s, so after n cycles the set-point
  // has gone 0.04 * 0.004 * n (n + 1) / 2 = 0.16 mm * n (n + 1) / 2: 5.76 mm after 8.
  ServoModel servo(kr6_like());
  servo.reset({0, 0, 0});
  for (int k = 1; k <= 8; ++k) {
    servo.cycle({0.1, 0, 0});
    EXPECT_NEAR(servo.velocity_m_s().x(), 0.04 * k, 1e-12) << k;
    EXPECT_NEAR(servo.setpoint().x_m, 0.16e-3 * k * (k + 1) / 2, 1e-12) << k;
  }
  EXPECT_NEAR(servo.setpoint().y_m, 0.0, 1e-15);
}

TEST(ServoModel, SpeedNeverAboveTheLimit) {
  ServoParams p = kr6_like();
  p.max_speed_m_s = 0.2;  // reached after 5 cycles: 2.4 mm, then 0.8 mm per cycle
  ServoModel servo(p);
  servo.reset({0, 0, 0});
  for (int k = 1; k <= 20; ++k) {
    servo.cycle({0.1, 0.05, 0});
    EXPECT_LE(servo.velocity_m_s().norm(), 0.2 + 1e-12);
  }
  EXPECT_NEAR(servo.velocity_m_s().norm(), 0.2, 1e-12);
  EXPECT_NEAR(servo.setpoint().position_m().norm(), 2.4e-3 + 15 * 0.8e-3, 1e-9);
}

TEST(ServoModel, AStepLongerThanAControlStepCarriesOverAndStopsOnTheGoal) {
  // 20 mm from rest at 10 m/s^2: a triangle of 2 sqrt(d / a) = 89 ms, i.e. three 32 ms
  // control steps; the set-point never passes the goal and changes speed by <= a dt.
  ServoModel servo(kr6_like());
  servo.reset({0, 0, 0});
  Eigen::Vector2d previous = Eigen::Vector2d::Zero();
  double max_x = 0;
  int arrived_at = -1;
  for (int k = 1; k <= 40; ++k) {
    servo.cycle({0.02, 0, 0});
    EXPECT_LE((servo.velocity_m_s() - previous).norm(), 0.04 + 1e-12) << k;
    previous = servo.velocity_m_s();
    max_x = std::max(max_x, servo.setpoint().x_m);
    if (k == 8) {
      EXPECT_LT(servo.setpoint().x_m, 0.01);  // still far after one control step
    }
    if (arrived_at < 0 && std::abs(servo.setpoint().x_m - 0.02) < 1e-12) arrived_at = k;
  }
  EXPECT_LE(max_x, 0.02 + 1e-12);
  EXPECT_GE(arrived_at, 22);  // 89 ms / 4 ms
  EXPECT_LE(arrived_at, 26);
  EXPECT_NEAR(servo.velocity_m_s().norm(), 0.0, 1e-12);
}

TEST(ServoModel, BrakingSpeedIsExactInDiscreteTime) {
  const double a = 10, dt = 0.004;                              // a dt = 0.04 m/s, a dt^2 = 0.16 mm
  EXPECT_NEAR(braking_speed_m_s(0.0001, a, dt), 0.025, 1e-12);  // under 0.16 mm: land in one cycle
  EXPECT_NEAR(braking_speed_m_s(0.00048, a, dt), 0.08, 1e-12);  // 0.08 then 0.04 m/s: 0.48 mm
  const double v = braking_speed_m_s(0.05, a, dt);
  EXPECT_NEAR(braking_speed_m_s(0.05 - v * dt, a, dt), v - a * dt, 1e-12);
  EXPECT_NEAR(v, std::sqrt(2 * a * 0.05), 0.03);  // the continuous sqrt(2 a d), nearly
  EXPECT_EQ(braking_speed_m_s(0.0, a, dt), 0.0);
}

TEST(ServoModel, UnlimitedServoReachesTheGoalInOneCycle) {
  ServoModel servo(ServoParams{0.004, 0, 0, 0, 0});
  servo.reset({0, 0, 0});
  servo.cycle({0.03, -0.01, 0.2});
  EXPECT_NEAR(servo.measured().x_m, 0.03, 1e-15);
  EXPECT_NEAR(servo.measured().y_m, -0.01, 1e-15);
  EXPECT_NEAR(servo.measured().yaw_rad, 0.2, 1e-15);
}

TEST(ServoModel, FirstOrderLagReaches63PercentAfterOneTau) {
  EXPECT_NEAR(lag_fraction(0.004, 0.012), 1 - std::exp(-1.0 / 3), 1e-15);
  EXPECT_EQ(lag_fraction(0.004, 0.0), 1.0);
  ServoModel servo(ServoParams{0.004, 0, 0, 0, 0.012});  // the set-point jumps, the TCP lags
  servo.reset({0, 0, 0});
  for (int k = 0; k < 3; ++k) servo.cycle({0.01, 0, 0});
  EXPECT_NEAR(servo.setpoint().x_m, 0.01, 1e-15);
  EXPECT_NEAR(servo.measured().x_m, 0.01 * (1 - std::exp(-1.0)), 1e-12);  // 6.32 mm
  for (int k = 0; k < 3; ++k) servo.cycle({0.01, 0, 0});
  EXPECT_NEAR(servo.measured().x_m, 0.01 * (1 - std::exp(-2.0)), 1e-12);
}

TEST(ServoModel, YawTurnsWithinItsRate) {
  ServoModel servo(ServoParams{0.004, 0, 0, 4.0, 0});  // 16 mrad per cycle
  servo.reset({0, 0, 0});
  servo.cycle({0, 0, 0.1});
  EXPECT_NEAR(servo.setpoint().yaw_rad, 0.016, 1e-15);
  for (int k = 0; k < 10; ++k) servo.cycle({0, 0, 0.1});
  EXPECT_NEAR(servo.setpoint().yaw_rad, 0.1, 1e-15);
}

TEST(ServoModel, AGoalThatTurnsBendsTheVelocityWithinTheAccelerationBound) {
  ServoModel servo(kr6_like());
  servo.reset({0, 0, 0});
  for (int k = 0; k < 20; ++k) servo.cycle({1.0, 0, 0});
  Eigen::Vector2d previous = servo.velocity_m_s();
  for (int k = 0; k < 20; ++k) {
    servo.cycle({servo.setpoint().x_m, 1.0, 0});  // now sideways
    EXPECT_LE((servo.velocity_m_s() - previous).norm(), 0.04 + 1e-12);
    previous = servo.velocity_m_s();
  }
}

TEST(ServoModel, RefusesANonPositiveCycle) {
  EXPECT_THROW(ServoModel(ServoParams{0, 0, 0, 0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace vpf::sim
