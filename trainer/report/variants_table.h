#pragma once
// `vpf eval --table [--baseline ROW] ROW|COLUMN=FILE.json ...`: many eval files in one
// grid, a policy per row and a condition (path, workbench) per column — the variants
// table of docs/variants.md. Each cell gives the median of the runs' mean errors, the mean, and
// how many runs completed; a star marks a cell whose errors differ from the baseline
// row's in the same column (two-sided Mann-Whitney U, p < 0.05). Rows and columns keep
// the order they first appear in. Exit status: 0 ok, 1 a file missing or malformed
// (named), 2 bad usage (the entry named).

#include <iosfwd>
#include <string>
#include <vector>

#include "trainer/report/eval_result.h"

namespace vpf::report {

struct TableCell {
  std::string row, column;
  EvalResult result;
};

// Throws std::invalid_argument when the baseline names no row.
std::string format_variants_table(const std::vector<TableCell>& cells, const std::string& baseline_row);

int run_table(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace vpf::report
