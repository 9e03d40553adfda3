#pragma once
// Runs a sub-command's body and turns every escaping exception into one clear
// error line and an exit code, so no vpf command ever ends in a crash trace.

#include <functional>
#include <string>

namespace vpf {

constexpr int kExitOk = 0;
constexpr int kExitError = 1;
constexpr int kExitUsage = 2;

// `command` is what the user typed, e.g. "vpf sim"; it prefixes every error line.
int run_command(const std::string& command, const std::function<int()>& body);

}  // namespace vpf
