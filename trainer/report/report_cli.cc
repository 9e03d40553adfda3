#include "trainer/report/report_cli.h"

#include "pipeline/errors.h"

namespace vpf::report {

std::optional<int> parse_subcommand(CliArgs& cli, const std::vector<std::string>& args, std::ostream& err) {
  std::vector<const char*> argv{cli.command().c_str()};
  for (const std::string& a : args) argv.push_back(a.c_str());
  try {
    if (!cli.parse(static_cast<int>(argv.size()), argv.data())) return 0;
  } catch (const UsageError& e) {
    const std::string help = cli.help_text();
    err << cli.command() << ": " << e.what() << "\n" << help.substr(0, help.find('\n')) << "\n";  // the usage line
    return 2;
  }
  return std::nullopt;
}

}  // namespace vpf::report
