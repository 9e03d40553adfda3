#pragma once
// The two paths of the paper (paper §3), rebuilt from the facts it gives. The paper does not
// give the functions [ours]: these are designed to match its counts and sizes exactly.
// Both are deterministic: the same waypoints on every call and every machine.

#include <string>
#include <vector>

#include "task/path/path.h"
#include "task/path/path_pieces.h"

namespace vpf::task {

// Training path, "train": 16 sub-paths of linear and sinusoidal functions joined into one
// path of exactly 362 waypoints, consecutive waypoints 1-2 cm apart (1.36-1.45 cm).
// It winds across the bench as a boustrophedon of five rows (y = 0.34, 0.17, 0, -0.17,
// -0.34 m, rows alternately in +x and -x), each row one to three pieces, the rows joined by
// four connectors (a vertical line, a half-sine U-turn, a slanted line, a vertical line).
// The junctions are what a policy must learn: direction changes of 22-119° between pieces
// (82°, 111° and 119° at connector corners, 23-67° where lines meet sines, a 22° "^" of two
// ramps). Rows keep at least 10 cm apart, so a camera image shows one stretch of line (or
// the two legs of one corner), never two rows.
// Inside x in [-0.47, 0.47], y in [-0.37, 0.375] m; total length 5.15 m.
Path builtin_training_path();

// Test path, "test": a function y = f(x) of 5 sub-functions, traversed in +x,
// 146 waypoints (145 steps), spanning exactly 920 mm in x and 760 mm in y, centred on the
// bench: from (-0.46, -0.38) to (0.46, 0.38) m. Pieces, left to right:
//   x in [-0.46, -0.28]  linear ramp, slope 0.5
//   x in [-0.28, -0.08]  sine (amplitude 4 cm, one 20 cm period) on the same ramp
//   x in [-0.08,  0.12]  cubic smoothstep rising 25 cm
//   x in [ 0.12,  0.30]  circular arc, radius 12 cm, a 4 cm hump
//   x in [ 0.30,  0.46]  tanh step rising 32 cm to the end
// Consecutive waypoints are equally spaced in arc length within each piece (9.4-9.7 mm);
// total length 1.385 m. Junction kinks of 34°, 51°, 37° and 66°.
Path builtin_test_path();

// The sub-paths the two paths are sampled from (16 and 5), in travel order; the paths are
// sample_pieces(pieces, 361) and sample_pieces(pieces, 145) (the test path's two end
// points pinned to the exact corners). For drawing the continuous curves, or checking.
std::vector<PieceCurve> builtin_training_pieces();
std::vector<PieceCurve> builtin_test_pieces();

// "train", "test", or one of extra_paths.h (uturn, spiral, sarcs, corners); anything else throws std::invalid_argument
// naming the valid names.
Path builtin_path(const std::string& name);

// The names builtin_path accepts, for help texts and error messages.
std::vector<std::string> builtin_path_names();

}  // namespace vpf::task
