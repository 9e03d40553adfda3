// The arm behind RSI that the emulator and the sim's realistic cell share: a correction
// reaches the set-point after RSI's delay, the measured TCP follows it with a first-order
// lag, and an ideal arm (no lag, delay <= 1) follows the next cycle.
#include "robot_gateway/rsi/arm_model.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "robot_gateway/rsi/kr6_cell.h"

namespace vpf::gateway {
namespace {

TEST(ArmModel, ACorrectionReachesTheSetPointTwoCyclesLaterAndTheTcpLagsIt) {
  ArmModel arm(ArmParams{0.004, 0.012, 2});
  arm.reset({500, 0, 800, 180, 0, 180});
  arm.advance();  // cycle 1: the controller reports, the gateway answers 1 mm
  arm.correct({.x_mm = 1.0});
  arm.advance();  // cycle 2: interpolated, not there yet
  EXPECT_DOUBLE_EQ(arm.setpoint().x_mm, 500);
  EXPECT_TRUE(arm.corrections_in_flight());
  arm.advance();  // cycle 3: in RSol; RIst closes 1 - exp(-4/12) of the gap
  EXPECT_DOUBLE_EQ(arm.setpoint().x_mm, 501);
  EXPECT_FALSE(arm.corrections_in_flight());
  const double lag = 1 - std::exp(-1.0 / 3);
  EXPECT_NEAR(arm.measured().x_mm, 500 + lag, 1e-12);
  for (int k = 0; k < 3; ++k) arm.advance();  // three cycles = one tau more: 63 % of the rest
  EXPECT_NEAR(arm.measured().x_mm, 501 - (1 - lag) * std::exp(-1.0), 1e-12);
  EXPECT_DOUBLE_EQ(arm.measured().z_mm, 800);  // only what was corrected moves
}

TEST(ArmModel, AnIdealArmFollowsTheNextCycle) {
  for (int delay : {0, 1}) {
    ArmModel arm(ArmParams{0.004, 0.0, delay});
    arm.reset({});
    arm.advance();
    arm.correct({.y_mm = -2.0, .a_deg = 0.5});
    arm.advance();
    EXPECT_DOUBLE_EQ(arm.measured().y_mm, -2.0) << delay;
    EXPECT_DOUBLE_EQ(arm.measured().a_deg, 0.5) << delay;
  }
}

TEST(ArmModel, DefaultsAreTheKr6CellsAndBadParametersAreNamed) {
  const ArmParams defaults;
  EXPECT_DOUBLE_EQ(defaults.servo_tau_s, kKr6RsiSettle.servo_tau_s);
  EXPECT_EQ(defaults.correction_delay_cycles, kKr6RsiSettle.correction_delay_cycles);
  auto message = [](ArmParams p) -> std::string {
    try {
      ArmModel arm(p);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message({0.0, 0.012, 2}).find("cycle_s"), std::string::npos);
  EXPECT_NE(message({0.004, -1, 2}).find("servo_tau_s"), std::string::npos);
  EXPECT_NE(message({0.004, 0.012, 51}).find("correction_delay_cycles"), std::string::npos);
  EXPECT_THROW(parse_motion_mode("fast"), std::invalid_argument);
  EXPECT_EQ(parse_motion_mode(motion_mode_name(MotionMode::kStream)), MotionMode::kStream);
}

}  // namespace
}  // namespace vpf::gateway
