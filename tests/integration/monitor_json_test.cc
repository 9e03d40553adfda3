// `vpf monitor --json --duration S` in one process sees what `vpf sim --mode expert
// --path FILE.csv` publishes in another: the user contract of the foundation issue.
// DDS domains: 115.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "tests/integration/child_process.h"

namespace vpf::testing {
namespace {

long json_count(const std::string& json, const std::string& topic) {
  const std::regex pattern("\"" + topic + "\":\\{\"count\":([0-9]+),\"lost\":([0-9]+)");
  std::smatch match;
  if (!std::regex_search(json, match, pattern)) return -1;
  return std::stol(match[1]);
}

TEST(MonitorJson, SummarisesAnExpertEpisodeFromACsvPath) {
  const auto csv = std::filesystem::temp_directory_path() / ("vpf_monitor_" + std::to_string(getpid()) + ".csv");
  {
    std::ofstream out(csv);
    out << "x_m,y_m\n";
    for (int i = 0; i <= 40; ++i) out << -0.2 + 0.01 * i << "," << 0.05 * std::sin(i * 0.15) << "\n";
  }
  ChildProcess monitor("vpf-monitor", {"--json", "--duration", "8", "--reliable", "--domain", "115"});
  ChildProcess sim("vpf-sim", {"--path", csv.string(), "--domain", "115", "--quiet"});
  ASSERT_EQ(sim.wait(std::chrono::seconds(40)), 0) << sim.stderr_text();
  ASSERT_EQ(monitor.wait(std::chrono::seconds(40)), 0) << monitor.stderr_text();
  const std::string json = monitor.stdout_text();
  EXPECT_EQ(json_count(json, "vpf/observation"), 40) << json;
  EXPECT_EQ(json_count(json, "vpf/action"), 40) << json;
  EXPECT_EQ(json_count(json, "vpf/step_result"), 40) << json;
  EXPECT_NE(json.find("\"episodes\":{\"begun\":1,\"ended\":1"), std::string::npos) << json;
  EXPECT_NE(json.find("\"reason\":\"path_complete\""), std::string::npos) << json;
  std::filesystem::remove(csv);
}

}  // namespace
}  // namespace vpf::testing
