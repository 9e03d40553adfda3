#pragma once
// Test paths beyond the paper ("any path, not only y = f(x)"): shapes that turn back
// on themselves, which the paper's method cannot be asked to follow with a fixed heading.
// Never used for training; the policy meets them first in evaluation. All inside the
// 1.0 x 0.84 m workbench, waypoints 12 mm apart, deterministic.
//   "uturn"   a serpentine of three rows joined by U-turns of radius 7, 10 and 5 cm
//   "spiral"  an Archimedean spiral inwards, counter-clockwise, one turn, radius 36 cm down to
//           17 cm. Known limit: in "-x" (outwards, clockwise) the IRB 4600's wrist axis A6
//           runs out of range after about 0.65 turns, because the camera turns with the path
//           and the episode starts A6 near one end of its range; evaluate it in "+x".
//   "sarcs"   an S-curve of five alternating semicircles, radii 10, 7, 5, 8, 10 cm
//   "corners" a stair of straight lines with 90 and ~60 degree corners rounded to 3 cm

#include <string>
#include <vector>

#include "task/path/path.h"

namespace vpf::task {

inline constexpr double kExtraPathSpacingM = 0.012;

std::vector<std::string> extra_path_names();
// Throws std::invalid_argument for another name.
Path extra_path(const std::string& name);

}  // namespace vpf::task
