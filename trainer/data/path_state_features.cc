#include "trainer/data/path_state_features.h"

namespace vpf::trainer {

CriticState path_state_features(const msg::PathState& s) {
  return {static_cast<float>(s.lateral_offset_m() / kLateralScale_m),
          static_cast<float>(s.heading_error_rad() / kHeadingScale_rad), static_cast<float>(s.to_go_m()),
          static_cast<float>(s.progress())};
}

}  // namespace vpf::trainer
