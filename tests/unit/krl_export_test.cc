// `vpf export krl` output parses as the KRL structure it claims: header, DEF/END,
// $VEL.CP, one PTP approach and one LIN per further point, in the workbench BASE frame.
#include "robot_gateway/krl/krl_export.h"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>

namespace vpf::gateway {
namespace {

task::Path wavy_line(size_t n) {
  task::Path path{"wavy", {}};
  for (size_t i = 0; i < n; ++i) path.waypoints_m.emplace_back(-0.3 + 0.01 * i, 0.02 * std::sin(0.2 * i));
  return path;
}

struct ParsedKrl {
  std::string def_name;
  double vel_cp = -1;
  size_t ptp = 0, lin = 0, blended = 0;
  std::vector<std::pair<double, double>> points_mm;
  bool ends = false;
};

ParsedKrl parse(const std::string& src) {
  ParsedKrl k;
  const std::regex def(R"(^DEF ([A-Za-z][A-Za-z0-9_]*)\( \)$)");
  const std::regex vel(R"(^\s*\$VEL\.CP = ([0-9.]+)$)");
  const std::regex move(
      R"(^\s*(PTP|LIN) \{X (-?[0-9.]+), Y (-?[0-9.]+), Z (-?[0-9.]+), A (-?[0-9.]+), B (-?[0-9.]+), C (-?[0-9.]+)\}( C_DIS)?$)");
  std::istringstream in(src);
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_match(line, m, def)) k.def_name = m[1];
    if (std::regex_match(line, m, vel)) k.vel_cp = std::stod(m[1]);
    if (std::regex_match(line, m, move)) {
      (m[1] == "PTP" ? k.ptp : k.lin) += 1;
      k.blended += m[8].matched;
      k.points_mm.emplace_back(std::stod(m[2]), std::stod(m[3]));
    }
    if (line == "END") k.ends = true;
  }
  return k;
}

TEST(KrlExport, StructureSpeedAndOneLinPerPoint) {
  KrlExportOptions options;
  options.smoothing_weight = 0;
  const std::string src = krl_program(wavy_line(50), options);
  EXPECT_EQ(src.rfind("&ACCESS RVP\n&REL 1\n", 0), 0u);
  const ParsedKrl k = parse(src);
  EXPECT_EQ(k.def_name, "vpf_path");
  EXPECT_DOUBLE_EQ(k.vel_cp, 2.0);
  EXPECT_EQ(k.ptp, 1u);
  EXPECT_EQ(k.lin, 49u);
  EXPECT_EQ(k.blended, 48u);  // all but the last LIN blend
  EXPECT_TRUE(k.ends);
  ASSERT_EQ(k.points_mm.size(), 50u);
  EXPECT_NEAR(k.points_mm[10].first, (-0.3 + 0.1) * 1e3, 1e-3);  // metres -> mm, unsmoothed
  EXPECT_NEAR(k.points_mm[10].second, 0.02 * std::sin(2.0) * 1e3, 1e-3);
}

TEST(KrlExport, SmoothingRemovesJitterButKeepsTheEnds) {
  task::Path jittery = wavy_line(80);
  for (size_t i = 1; i + 1 < jittery.waypoints_m.size(); ++i) jittery.waypoints_m[i].y() += (i % 2 ? 0.002 : -0.002);
  KrlExportOptions options;
  options.smoothing_weight = 5.0;
  const ParsedKrl k = parse(krl_program(jittery, options));
  ASSERT_EQ(k.points_mm.size(), 80u);
  EXPECT_NEAR(k.points_mm.front().first, -300.0, 1e-3);
  EXPECT_NEAR(k.points_mm.back().second, jittery.waypoints_m.back().y() * 1e3, 1e-3);
  double second_difference_mm = 0;
  for (size_t i = 1; i + 1 < k.points_mm.size(); ++i)
    second_difference_mm += std::abs(k.points_mm[i - 1].second - 2 * k.points_mm[i].second + k.points_mm[i + 1].second);
  EXPECT_LT(second_difference_mm / 78, 2.0);  // the raw zig-zag alone is 8 mm per point
}

TEST(KrlExport, RefusesWhatAControllerWould) {
  KrlExportOptions fast;
  fast.speed_m_s = 3.0;
  EXPECT_THROW(krl_program(wavy_line(5), fast), std::invalid_argument);
  KrlExportOptions bad_name;
  bad_name.program_name = "9lives";
  EXPECT_THROW(krl_program(wavy_line(5), bad_name), std::invalid_argument);
  EXPECT_THROW(krl_program(wavy_line(1), KrlExportOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace vpf::gateway
