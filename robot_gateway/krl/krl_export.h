#pragma once
// A followed trajectory as a KUKA KRL program of LIN moves at a set $VEL.CP: the
// paper's way of running a generated path on the real robot (paper §7: "LIN moves at
// 2 m/s between path points"). The trajectory is smoothed first (sparse least squares,
// CHOLMOD), since a policy's trajectory carries step-to-step jitter that a LIN chain
// would turn into vibration.
//
// Coordinates: the program moves in a BASE frame that must be taught on the robot as the
// workbench frame (origin at the workbench centre, x right, y up, z up; e.g. with the
// 3-point method), so X/Y are the trajectory's metres times 1000 and Z is the tool height.

#include <string>

#include "task/path/path.h"

namespace vpf::gateway {

struct KrlExportOptions {
  std::string program_name = "vpf_path";  // DEF name: letters, digits, '_', <= 24 chars
  double speed_m_s = 2.0;                 // $VEL.CP; paper §7: the paper's real-robot runs
  double acceleration_m_s2 = 2.3;         // $ACC.CP (KR AGILUS default range)
  double approximation_mm = 1.0;          // $APO.CDIS: blend LIN moves within this distance
  double tool_height_mm = 200.0;          // Z of every point: camera height above the bench
  // Tool orientation, KUKA ABC (ZYX Euler, deg): the tool X axis is its working direction,
  // so B = 90 points it straight down.
  double a_deg = 0.0, b_deg = 90.0, c_deg = 0.0;
  int base_index = 1;               // BASE_DATA[n] taught as the workbench frame
  int tool_index = 1;               // TOOL_DATA[n]: the camera/pen tool
  double smoothing_weight = 1.0;    // 0: no smoothing
  double resample_spacing_m = 0.0;  // > 0: equal spacing before smoothing
  std::string source;               // where the trajectory came from, for the header
};

// Throws std::invalid_argument for options a controller would refuse (speed outside
// 0 < v <= 2 m/s, a bad program name, ...).
std::string krl_program(const task::Path& trajectory, const KrlExportOptions& options);

}  // namespace vpf::gateway
