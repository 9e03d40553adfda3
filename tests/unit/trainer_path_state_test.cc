// vpf/path_state -> the asymmetric critic's input: order and scales by hand.
#include <gtest/gtest.h>

#include "trainer/data/path_state_features.h"

namespace vpf::trainer {
namespace {

TEST(TrainerPathState, FeaturesAreScaledToOrderOne) {
  msg::PathState s;
  s.lateral_offset_m(-0.005);  // half of Eq. 9's 10 mm band, right of the path
  s.heading_error_rad(0.05);
  s.to_go_m(0.7);
  s.progress(0.3);
  const CriticState f = path_state_features(s);
  EXPECT_FLOAT_EQ(f[0], -0.5f);
  EXPECT_FLOAT_EQ(f[1], 0.5f);
  EXPECT_FLOAT_EQ(f[2], 0.7f);
  EXPECT_FLOAT_EQ(f[3], 0.3f);
}

}  // namespace
}  // namespace vpf::trainer
