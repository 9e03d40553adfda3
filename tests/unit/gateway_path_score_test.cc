// The gateway's view of a known path: the Eq. 9 reward and Eq. 10 distance it reports in
// vpf/step_result, and the path state it publishes for an asymmetric critic, by hand.
#include <gtest/gtest.h>

#include "robot_gateway/gateway/path_score.h"

namespace vpf::gateway {
namespace {

const sim::Path kLine{"line", {{0.0, 0.0}, {1.0, 0.0}}};

TEST(GatewayPathScore, ScoresAStepAndPlacesThePoseBesideThePath) {
  PathScore path(kLine, 0.1);
  const StepScore s = path.score({0.03, 0.004});
  EXPECT_NEAR(s.distance_m, 0.004, 1e-12);
  EXPECT_NEAR(s.progress, 0.03, 1e-12);
  EXPECT_DOUBLE_EQ(s.reward, 10.0);  // Eq. 9: within 10 mm
  EXPECT_FALSE(s.complete);
  EXPECT_FALSE(s.off_track);
  const sim::PathRelativePose r = path.relative({0.03, 0.004}, -0.2);
  EXPECT_NEAR(r.lateral_offset_m, 0.004, 1e-12);  // left of +x travel
  EXPECT_NEAR(r.heading_error_rad, -0.2, 1e-12);
  EXPECT_NEAR(r.to_go_m, 0.97, 1e-12);
  EXPECT_NEAR(r.progress, 0.03, 1e-12);
  EXPECT_TRUE(path.score({0.06, -0.2}).off_track);
}

}  // namespace
}  // namespace vpf::gateway
