// Log lines: level, UTC timestamp and command on each; the command line sets the level.
#include "pipeline/log.h"

#include <gtest/gtest.h>

#include <regex>

#include "pipeline/cli_args.h"

namespace vpf {
namespace {

struct RestoreLevel {
  LogLevel saved = log_level();
  ~RestoreLevel() { set_log_level(saved); }
};

TEST(Log, ALineHasATimestampTheCommandAndTheLevel) {
  RestoreLevel restore;
  set_log_level(LogLevel::info);
  set_log_command("vpf test");
  const std::string line = log_line_text(LogLevel::warning, "disk almost full");
  EXPECT_TRUE(std::regex_match(
      line, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z vpf test \[warning\] disk almost full\n)")))
      << line;
}

TEST(Log, LinesBelowTheLevelAreNotWritten) {
  RestoreLevel restore;
  set_log_level(LogLevel::warning);
  EXPECT_TRUE(log_line_text(LogLevel::info, "x").empty());
  EXPECT_FALSE(log_line_text(LogLevel::error, "x").empty());
  set_log_level(LogLevel::debug);
  EXPECT_FALSE(log_line_text(LogLevel::debug, "x").empty());
}

bool parse(CliArgs& args, std::vector<const char*> argv) {
  argv.insert(argv.begin(), "vpf-test");
  return args.parse(static_cast<int>(argv.size()), argv.data());
}

TEST(Log, VerboseAndQuietOnTheCommandLineSetTheLevel) {
  RestoreLevel restore;
  CliArgs verbose("vpf test", "t");
  ASSERT_TRUE(parse(verbose, {"--verbose"}));
  EXPECT_EQ(log_level(), LogLevel::debug);
  set_log_level(LogLevel::info);
  CliArgs quiet("vpf test", "t");
  quiet.add_switch("quiet", "q");
  ASSERT_TRUE(parse(quiet, {"--quiet"}));
  EXPECT_EQ(log_level(), LogLevel::warning);
  set_log_level(LogLevel::info);
  CliArgs plain("vpf test", "t");
  ASSERT_TRUE(parse(plain, {}));
  EXPECT_EQ(log_level(), LogLevel::info);
}

}  // namespace
}  // namespace vpf
