// Bad input to the command line gets one clear error line and a non-zero exit:
// a malformed path CSV, a missing URDF, an unknown flag, an unknown command.
// DDS domains: 114 (the commands fail before publishing anything).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/integration/child_process.h"

namespace vpf::testing {
namespace {

size_t line_count(const std::string& text) { return static_cast<size_t>(std::count(text.begin(), text.end(), '\n')); }

std::string write_temp(const std::string& name, const std::string& content) {
  const auto file = std::filesystem::temp_directory_path() / ("vpf_cli_" + std::to_string(getpid()) + "_" + name);
  std::ofstream(file) << content;
  return file.string();
}

TEST(CliErrors, MalformedPathCsvNamesFileAndLine) {
  const std::string csv = write_temp("bad.csv", "x_m,y_m\n0.0,0.0\n0.01,abc\n");
  std::string err;
  const int code = run_to_end("vpf-sim", {"--path", csv, "--domain", "114", "--quiet"}, &err);
  EXPECT_EQ(code, 1);
  EXPECT_NE(err.find(csv + ":3"), std::string::npos) << err;
  EXPECT_EQ(line_count(err), 1u) << err;
  std::filesystem::remove(csv);
}

TEST(CliErrors, PathOutOfReachIsRefused) {
  const std::string csv = write_temp("far.csv", "x_m,y_m\n0.0,0.0\n0.01,0.0\n3.0,0.0\n");
  std::string err;
  EXPECT_EQ(run_to_end("vpf-sim", {"--path", csv, "--domain", "114", "--quiet"}, &err), 1);
  EXPECT_NE(err.find(csv + ":4"), std::string::npos) << err;
  std::filesystem::remove(csv);
}

TEST(CliErrors, MissingUrdfNamesTheFile) {
  std::string err;
  const int code = run_to_end("vpf-sim", {"--urdf", "/nonexistent/robot.urdf", "--domain", "114", "--quiet"}, &err);
  EXPECT_EQ(code, 1);
  EXPECT_NE(err.find("/nonexistent/robot.urdf"), std::string::npos) << err;
  EXPECT_NE(err.find("vpf sim: error:"), std::string::npos) << err;
}

TEST(CliErrors, UnknownFlagIsAUsageError) {
  std::string err;
  EXPECT_EQ(run_to_end("vpf-sim", {"--bogus"}, &err), 2);
  EXPECT_NE(err.find("unknown option '--bogus'"), std::string::npos) << err;
  EXPECT_EQ(line_count(err), 1u) << err;
  EXPECT_EQ(run_to_end("vpf-monitor", {"--json", "--duration"}, &err), 2);
  EXPECT_EQ(run_to_end("vpf-sim", {"--robot", "ur5"}, &err), 2);
  EXPECT_NE(err.find("irb4600"), std::string::npos) << err;
}

TEST(CliErrors, UmbrellaDispatchesAndRefusesUnknownCommands) {
  std::string err, out;
  EXPECT_EQ(run_to_end("vpf", {"sim", "--help"}, &err, &out), 0);
  EXPECT_NE(out.find("usage: vpf sim"), std::string::npos) << out;
  EXPECT_EQ(run_to_end("vpf", {"frobnicate"}, &err), 2);
  EXPECT_NE(err.find("unknown command 'frobnicate'"), std::string::npos) << err;
  EXPECT_EQ(run_to_end("vpf", {"sim", "--domain", "999"}, &err), 2);
  EXPECT_NE(err.find("0-232"), std::string::npos) << err;
}

// Every command answers -h and --version; vpf eval's reports are subcommands with their own help.
TEST(CliErrors, ShortHelpVersionAndEvalSubcommands) {
  std::string err, out;
  for (const char* command : {"vpf-sim", "vpf-record", "vpf-monitor", "vpf-gateway", "vpf-eval", "vpf-train"}) {
    EXPECT_EQ(run_to_end(command, {"-h"}, &err, &out), 0) << command << ": " << err;
    EXPECT_NE(out.find("usage: "), std::string::npos) << command << ": " << out;
  }
  EXPECT_EQ(run_to_end("vpf", {"--version"}, &err, &out), 0);
  EXPECT_EQ(out.rfind("vpf 0.", 0), 0u) << out;
  EXPECT_EQ(run_to_end("vpf-replay", {"--version"}, &err, &out), 0);
  EXPECT_NE(out.find("(git "), std::string::npos) << out;
  for (const char* report : {"compare", "table", "seeds"}) {
    EXPECT_EQ(run_to_end("vpf", {"eval", report, "--help"}, &err, &out), 0) << report << ": " << err;
    EXPECT_NE(out.find(std::string("usage: vpf eval ") + report), std::string::npos) << out;
  }
  EXPECT_EQ(run_to_end("vpf", {"eval", "compare", "only_one.json"}, &err), 2);
  EXPECT_NE(err.find("missing argument"), std::string::npos) << err;
  EXPECT_EQ(run_to_end("vpf-sim", {"--domain", "3", "--domain", "4"}, &err), 2) << "an option given twice";
}

}  // namespace
}  // namespace vpf::testing
