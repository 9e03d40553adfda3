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

// Everything but the flag at `i` itself, in any order.
std::vector<std::string> all_but(int argc, char** argv, int i) {
  std::vector<std::string> rest;
  for (int j = 1; j < argc; ++j)
    if (j != i) rest.emplace_back(argv[j]);
  return rest;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--table") {
      const std::vector<std::string> rest = all_but(argc, argv, i);
      return vpf::run_command("vpf eval --table", [&] { return vpf::report::run_table(rest, std::cout, std::cerr); });
    }
    if (std::string(argv[i]) == "--seeds") {
      const std::vector<std::string> rest = all_but(argc, argv, i);
      return vpf::run_command("vpf eval --seeds", [&] { return vpf::report::run_seeds(rest, std::cout, std::cerr); });
    }
    if (std::string(argv[i]) != "--compare") continue;
    const std::vector<std::string> rest = all_but(argc, argv, i);  // A.json B.json [--names A,B]
    return vpf::run_command("vpf eval --compare", [&] { return vpf::report::run_compare(rest, std::cout, std::cerr); });
  }
  vpf::exit_skipping_teardown(
      vpf::run_command("vpf eval", [&] { return vpf::policy::run_eval_command(argc, argv); }));
}
