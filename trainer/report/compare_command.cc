#include "trainer/report/compare_command.h"

#include <filesystem>
#include <ostream>

#include "trainer/report/eval_json.h"
#include "trainer/report/report_cli.h"
#include "trainer/report/table_iv.h"

namespace vpf::report {

int run_compare(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CliArgs cli("vpf eval compare", "Table IV of two eval files: medians, means, completion and p-values.");
  cli.add_option("names", "NAME_A,NAME_B", "the two columns' names (default: the files' stems)");
  cli.allow_positionals("A.json B.json", 2, 2);
  if (const auto exit_code = parse_subcommand(cli, args, err)) return *exit_code;
  const std::vector<std::string>& files = cli.positionals();
  const std::string names = cli.get("names");
  NamedResult a{std::filesystem::path(files[0]).stem().string(), {}};
  NamedResult b{std::filesystem::path(files[1]).stem().string(), {}};
  if (!names.empty()) {
    const auto comma = names.find(',');
    if (comma == std::string::npos || comma == 0 || comma + 1 == names.size() ||
        names.find(',', comma + 1) != std::string::npos) {
      err << "vpf eval compare: option '--names' expects NAME_A,NAME_B, got '" << names << "'\n";
      return 2;
    }
    a.name = names.substr(0, comma);
    b.name = names.substr(comma + 1);
  }
  try {
    a.result = read_eval_json(files[0]);
    b.result = read_eval_json(files[1]);
  } catch (const JsonError& e) {
    err << "vpf eval compare: " << e.what() << "\n";
    return 1;
  }
  out << format_table_iv(a, b);
  return 0;
}

}  // namespace vpf::report
