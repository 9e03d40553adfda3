#pragma once
// The command lines of vpf eval's report subcommands (compare, table, seeds), on the
// shared parser (pipeline/cli_args.h): -h, --version, `--`, one error naming what was wrong.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "pipeline/cli_args.h"

namespace vpf::report {

// Parses a subcommand's arguments into `cli`. Returns nothing when the command goes on, or
// its exit code: 0 after -h/--version (printed on stdout), 2 after a usage error (printed on
// `err` as "COMMAND: WHAT" and the usage line).
std::optional<int> parse_subcommand(CliArgs& cli, const std::vector<std::string>& args, std::ostream& err);

}  // namespace vpf::report
