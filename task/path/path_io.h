#pragma once
// Paths as CSV files: a header line `x_m,y_m`, then one waypoint per line, in travel order
// for direction "+x", workbench frame in metres. Lines starting with '#' are comments;
// blank lines, surrounding whitespace, CRLF line ends and a UTF-8 byte-order mark are
// tolerated, so files saved by spreadsheets and editors load as they are.
//
//   # the paper's test path, digitised from the photo
//   x_m,y_m
//   -0.46,-0.38
//   -0.45,-0.375

#include <string>

#include "task/path/path.h"
#include "task/path/path_validation.h"

namespace vpf::task {

// Reads and validates a path file. The waypoints are kept exactly as written (parsed
// correctly rounded, locale-independent); name = `file`. Any problem throws one PathError
// "FILE:LINE: problem" (or "FILE: problem" when the file cannot be read): missing or empty
// file, wrong header, wrong column count, a value that is not a number or not finite, and
// every check of validate_path (too few waypoints, duplicate or too-distant neighbours,
// outside the area or unreachable), with the waypoint's index and coordinates.
Path load_path_csv(const std::string& file, const PathLimits& limits = PathLimits{});

// As above, but resampled to equal arc-length spacing (resample_path) before the spacing
// checks, for hand-made files with few, far-apart points. Coordinates, area and
// reachability are checked on the file's own points (with line numbers) and again on the
// resampled ones. resample_spacing_m must be > 0.
Path load_path_csv(const std::string& file, const PathLimits& limits, double resample_spacing_m);

// Writes `path` so that load_path_csv reads back exactly the same doubles (shortest
// round-trip decimal form, std::to_chars: as exact as %.17g, but 0.1 is written "0.1"),
// after a comment line naming it. Throws PathError if the file cannot be written.
void save_path_csv(const Path& path, const std::string& file);

}  // namespace vpf::task
