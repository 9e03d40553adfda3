#include "robot_gateway/krl/krl_export.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "task/path/path_smoothing.h"

namespace vpf::gateway {
namespace {

void check(const KrlExportOptions& o, const task::Path& trajectory) {
  if (trajectory.waypoints_m.size() < 2) throw std::invalid_argument("the trajectory needs at least 2 points");
  if (!(o.speed_m_s > 0 && o.speed_m_s <= 2.0))
    throw std::invalid_argument("speed must be in (0, 2] m/s ($VEL.CP limit of the KR AGILUS)");
  if (!(o.acceleration_m_s2 > 0)) throw std::invalid_argument("acceleration must be > 0");
  if (o.approximation_mm < 0) throw std::invalid_argument("approximation distance must be >= 0");
  if (o.base_index < 0 || o.base_index > 32 || o.tool_index < 1 || o.tool_index > 16)
    throw std::invalid_argument("base index must be 0-32 and tool index 1-16");
  const std::string& name = o.program_name;
  bool valid = !name.empty() && name.size() <= 24 && std::isalpha(static_cast<unsigned char>(name[0]));
  for (char c : name) valid &= std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  if (!valid)
    throw std::invalid_argument("program name '" + name + "' is not a KRL name (letter, then letters, digits, _)");
}

std::string pose(double x_mm, double y_mm, const KrlExportOptions& o) {
  char text[160];
  std::snprintf(text, sizeof text, "{X %.3f, Y %.3f, Z %.3f, A %.3f, B %.3f, C %.3f}", x_mm, y_mm, o.tool_height_mm,
                o.a_deg, o.b_deg, o.c_deg);
  return text;
}

}  // namespace

std::string krl_program(const task::Path& trajectory, const KrlExportOptions& o) {
  check(o, trajectory);
  task::Path path = trajectory;
  if (o.resample_spacing_m > 0) path = task::resample_path(path, o.resample_spacing_m);
  if (o.smoothing_weight > 0) path = task::smooth_path(path, o.smoothing_weight);

  std::string src;
  char line[256];
  src += "&ACCESS RVP\n&REL 1\n";
  src += "DEF " + o.program_name + "( )\n";
  std::snprintf(line, sizeof line, ";vpf export krl: %zu points from %s, smoothing weight %.3g\n",
                path.waypoints_m.size(), o.source.empty() ? "a trajectory" : o.source.c_str(), o.smoothing_weight);
  src += line;
  std::snprintf(line, sizeof line, ";coordinates in BASE_DATA[%d] = the workbench frame (centre, x right, y up), mm\n",
                o.base_index);
  src += line;
  src += "  BAS(#INITMOV, 0)\n";
  std::snprintf(line, sizeof line, "  $BASE = BASE_DATA[%d]\n  $TOOL = TOOL_DATA[%d]\n", o.base_index, o.tool_index);
  src += line;
  std::snprintf(line, sizeof line, "  $VEL.CP = %.3f\n  $ACC.CP = %.3f\n  $APO.CDIS = %.3f\n", o.speed_m_s,
                o.acceleration_m_s2, o.approximation_mm);
  src += line;
  const auto& first = path.waypoints_m.front();
  src += "  PTP " + pose(first.x() * 1e3, first.y() * 1e3, o) + "\n";  // approach, joint-interpolated
  for (size_t i = 1; i < path.waypoints_m.size(); ++i) {
    const auto& p = path.waypoints_m[i];
    // Blend every move but the last, which must stop exactly at the path's end.
    src += "  LIN " + pose(p.x() * 1e3, p.y() * 1e3, o) + (i + 1 < path.waypoints_m.size() ? " C_DIS" : "") + "\n";
  }
  src += "END\n";
  return src;
}

}  // namespace vpf::gateway
