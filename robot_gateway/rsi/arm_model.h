#pragma once
// The arm behind RSI, as a KR 6 with RSI at 4 ms moves (kr6_cell.h): an on-time correction of
// cycle k enters the set-point (RSol) in cycle k + correction_delay_cycles (the controller
// interpolates it in k + 1, the axes get it in k + 2), and the measured TCP (RIst) follows the
// set-point with a first-order lag of servo_tau_s. The RSI emulator and the simulation's
// realistic cell both move their arm with it, so the sim predicts what the emulator does.
//
// Contract: reset() puts both poses at rest on a pose. Each cycle, advance() first (the due
// corrections into RSol, then RIst toward it), then the poses are what the controller
// reports, then correct() with that cycle's on-time correction (a cycle without one simply
// does not call it). No allocation after construction.

#include <cstdint>
#include <vector>

#include "robot_gateway/rsi/rsi_message.h"

namespace vpf::gateway {

struct ArmParams {
  double cycle_s = 0.004;           // in [0.001, 0.1]
  double servo_tau_s = 0.012;       // in [0, 0.5]; 0 = RIst is RSol
  int correction_delay_cycles = 2;  // in [0, 50]; below 1 acts as 1 (the next cycle)
};

// Throws std::invalid_argument naming the field out of range.
void validate(const ArmParams& params);

class ArmModel {
 public:
  explicit ArmModel(const ArmParams& params);  // validates
  void reset(const CartesianPose& pose);
  void advance();                              // one cycle
  void correct(const Correction& correction);  // this cycle's on-time correction

  const CartesianPose& setpoint() const { return setpoint_; }  // RSol
  const CartesianPose& measured() const { return measured_; }  // RIst
  bool corrections_in_flight() const { return !pending_.empty(); }

 private:
  struct Pending {
    std::uint64_t due_cycle;
    Correction correction;
  };
  ArmParams params_;
  double lag_ = 1.0;                // fraction of RSol - RIst that RIst closes per cycle
  std::uint64_t delay_cycles_ = 1;  // in effect
  std::uint64_t cycle_ = 0;
  std::vector<Pending> pending_;
  CartesianPose setpoint_, measured_;
};

}  // namespace vpf::gateway
