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

// Ends a process whose command is done and has destroyed its DDS participants: flushes
// stdio and Fast DDS's log, then leaves without running static destructors. Fast DDS 2.9's
// participant factory sleeps 100 ms in its destructor, on the critical path of short
// commands (vpf eval waits for its own sim's exit before it exits itself).
[[noreturn]] void exit_skipping_teardown(int code);

}  // namespace vpf
