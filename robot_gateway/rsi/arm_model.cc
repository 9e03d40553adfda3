#include "robot_gateway/rsi/arm_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vpf::gateway {

void validate(const ArmParams& p) {
  if (!(p.cycle_s >= 0.001 && p.cycle_s <= 0.1)) throw std::invalid_argument("ArmParams: cycle_s in [0.001, 0.1]");
  if (!(p.servo_tau_s >= 0 && p.servo_tau_s <= 0.5)) throw std::invalid_argument("ArmParams: servo_tau_s in [0, 0.5]");
  if (p.correction_delay_cycles < 0 || p.correction_delay_cycles > 50)
    throw std::invalid_argument("ArmParams: correction_delay_cycles in [0, 50]");
}

ArmModel::ArmModel(const ArmParams& params) : params_(params) {
  validate(params_);
  lag_ = params_.servo_tau_s > 0 ? 1.0 - std::exp(-params_.cycle_s / params_.servo_tau_s) : 1.0;
  delay_cycles_ = static_cast<std::uint64_t>(std::max(1, params_.correction_delay_cycles));
  pending_.reserve(delay_cycles_ + 1);  // one correction per cycle is in flight for delay cycles
}

void ArmModel::reset(const CartesianPose& pose) {
  setpoint_ = measured_ = pose;
  pending_.clear();
}

void ArmModel::advance() {
  ++cycle_;
  std::erase_if(pending_, [&](const Pending& p) {
    if (p.due_cycle > cycle_) return false;
    setpoint_.x_mm += p.correction.x_mm;
    setpoint_.y_mm += p.correction.y_mm;
    setpoint_.z_mm += p.correction.z_mm;
    setpoint_.a_deg += p.correction.a_deg;
    setpoint_.b_deg += p.correction.b_deg;
    setpoint_.c_deg += p.correction.c_deg;
    return true;
  });
  auto follow = [this](double& measured, double set) { measured += (set - measured) * lag_; };
  follow(measured_.x_mm, setpoint_.x_mm);
  follow(measured_.y_mm, setpoint_.y_mm);
  follow(measured_.z_mm, setpoint_.z_mm);
  follow(measured_.a_deg, setpoint_.a_deg);
  follow(measured_.b_deg, setpoint_.b_deg);
  follow(measured_.c_deg, setpoint_.c_deg);
}

void ArmModel::correct(const Correction& correction) { pending_.push_back({cycle_ + delay_cycles_, correction}); }

}  // namespace vpf::gateway
