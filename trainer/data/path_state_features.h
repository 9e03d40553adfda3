#pragma once
// vpf/path_state -> the asymmetric critic's input [ours]. Each quantity scaled so a typical
// value is of order 1: the lateral offset in units of Eq. 9's 10 mm band, the heading error
// in units of 0.1 rad, the arc length to go in metres (paths are 1-2 m), progress as is.
// Order and scales are part of a checkpoint's meaning: change them and old critics see
// other numbers.

#include "idl/vpf_topics.h"
#include "trainer/learning/ppo_rollout.h"

namespace vpf::trainer {

constexpr double kLateralScale_m = 0.010;
constexpr double kHeadingScale_rad = 0.1;

CriticState path_state_features(const msg::PathState& state);

}  // namespace vpf::trainer
