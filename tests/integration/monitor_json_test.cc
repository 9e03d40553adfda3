// `vpf monitor --json --duration S` in one process sees what `vpf sim --mode expert
// --path FILE.csv` publishes in another: what a user of the monitor relies on.
// DDS domains: 115.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "pipeline/json.h"
#include "tests/integration/child_process.h"

namespace vpf::testing {
namespace {

// The CSV's name holds a quote: the episode's path name is in the JSON, which must stay valid.
TEST(MonitorJson, SummarisesAnExpertEpisodeFromACsvPath) {
  const auto csv =
      std::filesystem::temp_directory_path() / ("vpf_monitor_\"quoted\"_" + std::to_string(getpid()) + ".csv");
  {
    std::ofstream out(csv);
    out << "x_m,y_m\n";
    for (int i = 0; i <= 40; ++i) out << -0.2 + 0.01 * i << "," << 0.05 * std::sin(i * 0.15) << "\n";
  }
  ChildProcess monitor("vpf-monitor", {"--json", "--duration", "8", "--reliable", "--domain", "115"});
  ChildProcess sim("vpf-sim", {"--path", csv.string(), "--domain", "115", "--quiet"});
  ASSERT_EQ(sim.wait(std::chrono::seconds(40)), 0) << sim.stderr_text();
  ASSERT_EQ(monitor.wait(std::chrono::seconds(40)), 0) << monitor.stderr_text();
  const std::string text = monitor.stdout_text();
  const Json json = parse_json(text, "vpf monitor --json");
  for (const char* topic : {"vpf/observation", "vpf/action", "vpf/step_result"}) {
    EXPECT_EQ(json["topics"][topic]["count"], 40) << topic << ": " << text;
    EXPECT_EQ(json["topics"][topic]["lost"], 0) << topic << ": " << text;
  }
  EXPECT_EQ(json["domain"], 115);
  EXPECT_EQ(json["episodes"]["begun"], 1) << text;
  EXPECT_EQ(json["episodes"]["ended"], 1) << text;
  const Json& last = json["episodes"]["last_end"];
  EXPECT_EQ(last["reason"], "path_complete") << text;
  EXPECT_NE(last["path"].get<std::string>().find("\"quoted\""), std::string::npos) << text;
  EXPECT_EQ(last["steps"], 40) << text;
  std::filesystem::remove(csv);
}

}  // namespace
}  // namespace vpf::testing
