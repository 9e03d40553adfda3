#include "trainer/report/variants_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>
#include <stdexcept>
#include <utility>

#include "trainer/report/eval_json.h"
#include "trainer/report/mann_whitney.h"
#include "trainer/report/report_cli.h"

namespace vpf::report {
namespace {

constexpr const char* kUsage = "usage: vpf eval table [--baseline ROW] ROW|COLUMN=FILE.json ...";
constexpr double kSignificance = 0.05;

void add_unique(std::vector<std::string>& order, const std::string& name) {
  if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
}

std::size_t completed_runs(const EvalResult& r) {
  return static_cast<std::size_t>(
      std::count_if(r.runs.begin(), r.runs.end(), [](const EvalRun& run) { return run.completed; }));
}

// "0.43 (0.45) 10/10 *": median (mean) mm, completed / runs, star when unlike the baseline.
std::string cell_text(const EvalResult& r, const EvalResult* baseline) {
  const std::vector<double> errors = error_samples_mm(r);
  if (errors.empty()) return "no runs";
  const Summary s = summarise(errors);
  char text[96];
  std::snprintf(text, sizeof text, "%.2f (%.2f) %zu/%zu", s.median, s.mean, completed_runs(r), r.runs.size());
  std::string out = text;
  if (baseline != nullptr && baseline != &r) {
    const std::vector<double> base = error_samples_mm(*baseline);
    if (!base.empty() && mann_whitney_u(errors, base).p_value < kSignificance) out += " *";
  }
  return out;
}

bool split_entry(const std::string& entry, TableCell& cell, std::string& file) {
  const auto eq = entry.find('=');
  if (eq == std::string::npos) return false;
  const std::string key = entry.substr(0, eq);
  const auto bar = key.find('|');
  if (bar == std::string::npos || bar == 0 || bar + 1 == key.size()) return false;
  cell.row = key.substr(0, bar);
  cell.column = key.substr(bar + 1);
  file = entry.substr(eq + 1);
  return !file.empty();
}

}  // namespace

std::string format_variants_table(const std::vector<TableCell>& cells, const std::string& baseline_row) {
  std::vector<std::string> rows, columns;
  std::map<std::pair<std::string, std::string>, const EvalResult*> grid;
  for (const TableCell& c : cells) {
    add_unique(rows, c.row);
    add_unique(columns, c.column);
    grid[{c.row, c.column}] = &c.result;
  }
  if (!baseline_row.empty() && std::find(rows.begin(), rows.end(), baseline_row) == rows.end())
    throw std::invalid_argument("--baseline '" + baseline_row + "' is none of the rows");

  std::string out = "| policy |";
  for (const std::string& c : columns) out += " " + c + " |";
  out += "\n|---|";
  for (std::size_t i = 0; i < columns.size(); ++i) out += "---|";
  out += "\n";
  for (const std::string& r : rows) {
    out += "| " + r + " |";
    for (const std::string& c : columns) {
      const auto it = grid.find({r, c});
      const auto base = grid.find({baseline_row, c});
      out +=
          " " +
          (it == grid.end() ? std::string("–") : cell_text(*it->second, base == grid.end() ? nullptr : base->second)) +
          " |";
    }
    out += "\n";
  }
  out +=
      "\nCell: median (mean) over the runs of each run's mean TCP-to-path error in mm (Eq. 10), then completed runs / "
      "runs.";
  if (!baseline_row.empty())
    out += "\n*: the errors differ from the " + baseline_row +
           " row's in the same column (two-sided Mann-Whitney U, p < 0.05).";
  return out + "\n";
}

int run_table(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CliArgs cli("vpf eval table", "A grid of many eval files: median, mean, completion, Mann-Whitney star.");
  cli.add_option("baseline", "ROW", "the row every other row is tested against (default: the first)");
  cli.allow_positionals("'ROW|COLUMN=FILE.json' ...", 1, 100000);
  if (const auto exit_code = parse_subcommand(cli, args, err)) return *exit_code;
  const std::string baseline = cli.get("baseline");
  std::vector<TableCell> cells;
  std::vector<std::string> seen;
  for (const std::string& entry : cli.positionals()) {
    TableCell cell;
    std::string file;
    if (!split_entry(entry, cell, file)) {
      err << "vpf eval table: entry '" << entry << "' is not ROW|COLUMN=FILE.json\n" << kUsage << "\n";
      return 2;
    }
    const std::string key = cell.row + "|" + cell.column;
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
      err << "vpf eval table: cell '" << key << "' given twice\n";
      return 2;
    }
    seen.push_back(key);
    try {
      cell.result = read_eval_json(file);
    } catch (const JsonError& e) {
      err << "vpf eval table: " << e.what() << "\n";
      return 1;
    }
    cells.push_back(std::move(cell));
  }
  if (cells.empty()) {
    err << "vpf eval table: no entries\n" << kUsage << "\n";
    return 2;
  }
  try {
    out << format_variants_table(cells, baseline);
  } catch (const std::invalid_argument& e) {
    err << "vpf eval table: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace vpf::report
