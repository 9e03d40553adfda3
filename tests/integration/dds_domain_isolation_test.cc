// Two DDS domains on one host do not see each other's samples: what tests (and
// users running several set-ups) rely on.
// DDS domains: 112, 113.
#include <gtest/gtest.h>

#include "tests/integration/child_process.h"
#include "tests/integration/dds_test_support.h"

namespace vpf::testing {
namespace {

TEST(DdsDomainIsolation, EachDomainGetsOnlyItsOwnSim) {
  Participant domain_a(test_dds(112));
  Participant domain_b(test_dds(113));
  Reader<msg::Episode> episodes_a(domain_a), episodes_b(domain_b);
  Reader<msg::Observation> observations_a(domain_a), observations_b(domain_b);

  ChildProcess sim_a("vpf-sim", {"--path", "test", "--domain", "112", "--quiet"});
  ChildProcess sim_b("vpf-sim", {"--path", "train", "--domain", "113", "--quiet"});

  // Read while they publish: a reliable reader that stops taking holds its writer back.
  std::vector<Sample<msg::Episode>> eps_a, eps_b;
  size_t count_a = 0, count_b = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while ((eps_a.size() < 2 || eps_b.size() < 2) && std::chrono::steady_clock::now() < deadline) {
    observations_a.take_each([&](const auto&) { ++count_a; }, std::chrono::milliseconds(5));
    observations_b.take_each([&](const auto&) { ++count_b; }, std::chrono::milliseconds(5));
    episodes_a.take_each([&](const auto& s) { eps_a.push_back(s); }, std::chrono::milliseconds(0));
    episodes_b.take_each([&](const auto& s) { eps_b.push_back(s); }, std::chrono::milliseconds(0));
  }
  ASSERT_EQ(sim_a.wait(std::chrono::seconds(30)), 0) << sim_a.stderr_text();
  ASSERT_EQ(sim_b.wait(std::chrono::seconds(30)), 0) << sim_b.stderr_text();
  while (observations_a.take_each([&](const auto&) { ++count_a; }, std::chrono::milliseconds(100))) {
  }
  while (observations_b.take_each([&](const auto&) { ++count_b; }, std::chrono::milliseconds(100))) {
  }
  ASSERT_EQ(eps_a.size(), 2u);
  ASSERT_EQ(eps_b.size(), 2u);
  for (const auto& e : eps_a) EXPECT_EQ(e.data.path_name(), "test");
  for (const auto& e : eps_b) EXPECT_EQ(e.data.path_name(), "train");

  EXPECT_EQ(count_a, eps_a[1].data.steps());
  EXPECT_EQ(count_b, eps_b[1].data.steps());
  EXPECT_NE(count_a, count_b);
}

}  // namespace
}  // namespace vpf::testing
