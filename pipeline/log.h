#pragma once
// Log lines with a level and a UTC timestamp, on stderr:
//   2026-12-18T18:20:01.123Z vpf bridge [info] client 127.0.0.1:50312 connected
// Every command's level comes from its command line (pipeline/cli_args.h): --verbose shows
// debug lines and Fast DDS's own warnings and notes; --quiet, where a command has it, leaves
// warnings and errors only. Progress lines and results (a command's real output) are not
// log lines and keep their own format.

#include <string>

namespace vpf {

enum class LogLevel { error = 0, warning = 1, info = 2, debug = 3 };

void set_log_level(LogLevel level);
LogLevel log_level();
bool log_enabled(LogLevel level);
void set_log_command(const std::string& command);  // "vpf bridge": the name on every line

// "2026-12-18T18:20:01.123Z vpf bridge [info] MESSAGE" (nothing when the level is off).
std::string log_line_text(LogLevel level, const std::string& message);
void log(LogLevel level, const std::string& message);
inline void log_error(const std::string& message) { log(LogLevel::error, message); }
inline void log_warning(const std::string& message) { log(LogLevel::warning, message); }
inline void log_info(const std::string& message) { log(LogLevel::info, message); }
inline void log_debug(const std::string& message) { log(LogLevel::debug, message); }

}  // namespace vpf
