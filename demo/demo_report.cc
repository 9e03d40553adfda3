#include "demo/demo_report.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "pipeline/duration_text.h"
#include "pipeline/errors.h"

namespace vpf::demo {

double eta_in_line_s(const std::string& line) {
  const size_t at = line.rfind("ETA ");
  if (at == std::string::npos) return -1;
  double a = 0, b = 0;
  char unit_a = 0, unit_b = 0;
  const int n = std::sscanf(line.c_str() + at + 4, "%lf%c%lf%c", &a, &unit_a, &b, &unit_b);
  if (n >= 4 && unit_a == 'h' && unit_b == 'm') return a * 3600 + b * 60;
  if (n >= 4 && unit_a == 'm' && unit_b == 's') return a * 60 + b;
  if (n >= 2 && unit_a == 's') return a;
  return -1;
}

std::string budgets_text(const DemoProfile& p) {
  std::ostringstream out;
  out << "- profile `" << p.name << "`\n"
      << "- collection: " << p.collect_episodes << " expert episode(s) on path `" << p.train_path
      << "`, directions alternating +x / -x, recipe `" << p.recipe << "`"
      << (p.recipe == "general"
              ? " (a generated path and a randomised workbench per episode + 1 corrective sample per step)"
          : p.recipe == "paper-fixed"
              ? " (drawn workbench, fixed camera heading, workbench-frame actions, direction cue)"
              : " (drawn workbench)")
      << (p.camera_args.empty() ? "" : "; every sim and evaluation with") <<
      [&] {
        std::string args;
        for (const std::string& arg : p.camera_args) args += " " + arg;
        return args.empty() ? std::string() : " `" + args.substr(1) + "`";
      }()
      <<
      [&] {
        std::string args;
        for (const std::string& arg : p.collect_extra_args) args += " " + arg;
        return args.empty() ? std::string() : "; collected with `" + args.substr(1) + "`";
      }()
      << (p.max_samples ? ", capped at " + std::to_string(p.max_samples) + " (image, action) pairs" : "") << "\n"
      << "- SL-only (" << sl_only_label(p) << "): " << 2 * p.sl_half_epochs << " epochs of `vpf train sl`"
      << " (paper §4 defaults otherwise: batch 32, MAE, Adam, ±10 % brightness, 90/10 split)\n"
      << "- hybrid (" << hybrid_label(p) << "): the same SL run's epoch-" << p.sl_half_epochs << " checkpoint + "
      << p.ppo_epochs << " epoch(s) of `vpf train ppo` on " << p.env_count
      << " `vpf sim --mode env` process(es) on path `" << p.ppo_path << "`";
  for (const std::string& arg : p.ppo_extra_args) out << (arg == p.ppo_extra_args.front() ? " (extra: " : " ") << arg;
  if (!p.ppo_extra_args.empty()) out << ")";
  out << "\n- training precision: " << p.precision
      << (p.precision == "bf16" ? " (CPU autocast; weights fp32; evaluation in fp32)" : "")
      << "\n- evaluation: " << p.eval_runs << " closed-loop runs per policy on path `" << p.eval_path
      << "`, alternating +x / -x, no exploration noise\n"
      << "- training seeds per arm: " << p.seeds
      << (p.seeds > 1 || p.first_seed != 1
              ? " (seeds " + std::to_string(p.first_seed) + "–" + std::to_string(p.first_seed + p.seeds - 1) + ")"
              : std::string())
      << (p.seeds > 1 ? " (each seed collects, trains and is evaluated on its own; compared across seeds)\n"
                      : " (no confidence interval across seeds: give --seeds K or --profile study)\n");
  return out.str();
}

std::string format_report_md(const DemoReport& r, const DemoProfile& p) {
  std::ostringstream out;
  out << "# vpf demo: SL-only against hybrid learning\n\n";
  if (!r.failure.empty()) out << "**FAILED:** " << r.failure << "\n\n";
  out << "Command: `" << r.command_line << "` (DDS domain " << r.domain << ", total wall time "
      << duration_text(r.total_s) << ")\n\n## Budgets\n"
      << budgets_text(p) << "\n## Stages\n\n"
      << "| stage | status | wall time | expected | detail |\n|---|---|---|---|---|\n";
  for (const StageTime& s : r.stages)
    out << "| " << s.name << " | " << s.status << " | " << duration_text(s.wall_s) << " | ~"
        << duration_text(s.expected_s) << " | " << s.detail << " |\n";
  if (!r.seeds_table.empty()) out << "\n## SL-only against hybrid across training seeds\n\n" << r.seeds_table;
  if (!r.table_iv.empty()) out << "\n## Table IV (this run)\n\n```\n" << r.table_iv << "```\n";
  if (!r.eval_summaries.empty()) {
    out << "\n## Evaluations\n\n```\n";
    for (const std::string& s : r.eval_summaries) out << s;
    out << "```\n";
  }
  out << "\n## Files\n\n";
  for (const auto& [file, what] : r.files) out << "- `" << file << "`: " << what << "\n";
  out << "- `logs/`: every child process's stdout and stderr (first line: its command)\n"
      << "\n## Commands run (in order, from the vpf bin folder)\n\n```\n";
  for (const std::string& c : r.commands) out << c << "\n";
  out << "```\n";
  return out.str();
}

void write_report_md(const DemoReport& report, const DemoProfile& profile, const std::string& file) {
  std::ofstream out(file);
  out << format_report_md(report, profile);
  if (!out.flush()) throw InputError("cannot write '" + file + "'");
}

}  // namespace vpf::demo
