// An expert episode published by `vpf sim` is received by another process complete,
// in order, nothing lost, observation and action paired by key: observations one per
// sample, and with --batch 8 to a sample on vpf/observation_batch (the reader is the same
// Reader<Observation>, and sees the same numbering).
// DDS domains: 110, 221.
#include <gtest/gtest.h>

#include "pipeline/writer.h"
#include "task/path/builtin_paths.h"
#include "tests/integration/child_process.h"
#include "tests/integration/dds_test_support.h"

namespace vpf::testing {
namespace {

constexpr uint32_t kDomain = 110;

int count_line_coloured_pixels(const msg::Observation& obs) {
  int count = 0;  // the paper line colour #782829, within anti-aliasing tolerance
  for (size_t i = 0; i < obs.pixels().size(); i += 3) {
    const auto& p = obs.pixels();
    if (std::abs(p[i] - 0x78) < 20 && std::abs(p[i + 1] - 0x28) < 20 && std::abs(p[i + 2] - 0x29) < 20) ++count;
  }
  return count;
}

class SimExpertDelivery : public ::testing::TestWithParam<bool> {};

TEST_P(SimExpertDelivery, TestPathEpisodeArrivesCompleteAndInOrder) {
  const bool batch = GetParam();
  const uint32_t domain = batch ? 221 : kDomain;
  Participant participant(test_dds(domain));
  Reader<msg::Observation> observations(participant);
  Reader<msg::Action> actions(participant);
  Reader<msg::Episode> episodes(participant);

  std::vector<std::string> args = {"--mode", "expert", "--path", "test", "--domain", domain_arg(domain), "--quiet"};
  if (batch) args.push_back("--batch");
  ChildProcess sim("vpf-sim", args);
  const size_t expected_steps = task::builtin_test_path().waypoints_m.size() - 1;  // 145

  std::vector<Sample<msg::Observation>> obs;
  std::vector<Sample<msg::Action>> act;
  std::vector<Sample<msg::Episode>> eps;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while ((obs.size() < expected_steps || act.size() < expected_steps || eps.size() < 2) &&
         std::chrono::steady_clock::now() < deadline) {
    observations.take_each([&](const auto& s) { obs.push_back(s); }, std::chrono::milliseconds(10));
    actions.take_each([&](const auto& s) { act.push_back(s); }, std::chrono::milliseconds(1));
    episodes.take_each([&](const auto& s) { eps.push_back(s); }, std::chrono::milliseconds(1));
  }
  ASSERT_EQ(sim.wait(std::chrono::seconds(30)), 0) << sim.stderr_text();

  ASSERT_EQ(obs.size(), expected_steps);
  ASSERT_EQ(act.size(), expected_steps);
  for (size_t i = 0; i < expected_steps; ++i) {
    EXPECT_EQ(obs[i].data.key().step(), i);
    EXPECT_EQ(obs[i].id.sequence_number, i + 1) << "lost or reordered";
    EXPECT_EQ(act[i].data.key().step(), i);
    EXPECT_EQ(act[i].data.source(), msg::SOURCE_EXPERT);
    EXPECT_EQ(obs[i].data.stamp_ns(), static_cast<int64_t>(i) * 32'000'000);
    // On the path, the camera sees the line.
    EXPECT_GT(count_line_coloured_pixels(obs[i].data), 64) << "step " << i;
    const double step_m = std::hypot(act[i].data.dx_m(), act[i].data.dy_m());
    EXPECT_GT(step_m, 0.001);
    EXPECT_LT(step_m, 0.03);
  }
  ASSERT_EQ(eps.size(), 2u);
  EXPECT_EQ(eps[0].data.event(), msg::EPISODE_BEGIN);
  EXPECT_EQ(eps[1].data.event(), msg::EPISODE_END);
  EXPECT_EQ(eps[1].data.reason(), msg::END_PATH_COMPLETE);
  EXPECT_EQ(eps[1].data.steps(), expected_steps);
  EXPECT_LT(eps[1].data.mean_distance_m(), 0.001);  // the expert stays on the line
  EXPECT_GT(eps[1].data.energy_j(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Observations, SimExpertDelivery, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "BatchesOf8" : "OnePerSample"; });

}  // namespace
}  // namespace vpf::testing
