#pragma once
// DIR/report.md of a demo run: what ran (commands, budgets), how long each stage took,
// the Table IV text, and where every file is. Written at the end and also when a stage
// fails (then with the failure on top), so a run folder always explains itself.

#include <string>
#include <utility>
#include <vector>

#include "demo/demo_profile.h"
#include "pipeline/duration_text.h"

namespace vpf::demo {

struct StageTime {
  std::string name;
  double expected_s = 0, wall_s = 0;
  std::string status = "running";  // "ok", "failed", "skipped", "running"
  std::string detail;
};

struct DemoReport {
  std::string command_line, out_dir;
  uint32_t domain = 0;
  std::vector<StageTime> stages;
  std::vector<std::string> commands;  // every child's command line, in start order
  std::string table_iv;               // vpf eval --compare's output (per seed)
  std::string seeds_table;            // vpf eval --seeds' Markdown (2 or more seeds)
  std::vector<std::string> eval_summaries;
  std::vector<std::pair<std::string, std::string>> files;  // path relative to DIR, what it is
  std::string failure;                                     // empty when every stage passed
  double total_s = 0;
};

std::string budgets_text(const DemoProfile& profile);  // one Markdown list
std::string format_report_md(const DemoReport& report, const DemoProfile& profile);
// Throws InputError naming the file when it cannot be written.
void write_report_md(const DemoReport& report, const DemoProfile& profile, const std::string& file);
using vpf::duration_text;  // "12.3s", "4m05s", "1h02m" (pipeline/duration_text.h)
// The seconds after "ETA " in a vpf progress line (duration_text's formats); -1 if none.
double eta_in_line_s(const std::string& line);

}  // namespace vpf::demo
