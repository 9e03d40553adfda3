// vpf eval: closed-loop evaluation of a policy (trainer/policy/eval_command.h) and the
// Table IV comparison of two eval files (trainer/report/compare_command.h), the grid of
// many (trainer/report/variants_table.h) and arms of training seeds (seed_comparison.h).
// Torch-free on purpose: this file compiles in a second.
#include <iostream>
#include <string>
#include <vector>

#include "pipeline/command_main.h"
#include "trainer/policy/eval_command.h"
#include "trainer/report/compare_command.h"
#include "trainer/report/seed_comparison.h"
#include "trainer/report/variants_table.h"

namespace {

// Everything but the subcommand at `i` itself, in any order.
std::vector<std::string> all_but(int argc, char** argv, int i) {
  std::vector<std::string> rest;
  for (int j = 1; j < argc; ++j)
    if (j != i) rest.emplace_back(argv[j]);
  return rest;
}

}  // namespace

// The report subcommands: `vpf eval compare|table|seeds ...`, or the same as a flag
// anywhere (`vpf eval --compare A.json B.json`, the older spelling).
using Report = int (*)(const std::vector<std::string>&, std::ostream&, std::ostream&);
struct ReportCommand {
  const char* word;
  const char* flag;
  const char* name;
  Report run;
};
constexpr ReportCommand kReports[] = {
    {"compare", "--compare", "vpf eval compare", vpf::report::run_compare},
    {"table", "--table", "vpf eval table", vpf::report::run_table},
    {"seeds", "--seeds", "vpf eval seeds", vpf::report::run_seeds},
};

int main(int argc, char** argv) {
  for (const ReportCommand& report : kReports)
    for (int i = 1; i < argc; ++i)
      if (argv[i] == std::string(report.flag) || (i == 1 && argv[i] == std::string(report.word))) {
        const std::vector<std::string> rest = all_but(argc, argv, i);
        return vpf::run_command(report.name, [&] { return report.run(rest, std::cout, std::cerr); });
      }
  vpf::exit_skipping_teardown(vpf::run_command("vpf eval", [&] { return vpf::policy::run_eval_command(argc, argv); }));
}
