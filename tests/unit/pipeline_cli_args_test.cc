// The shared command-line parser: strict about what it does not know.
#include "pipeline/cli_args.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "pipeline/dds_options.h"
#include "pipeline/errors.h"

namespace vpf {
namespace {

CliArgs make_args() {
  CliArgs args("vpf test", "a test command");
  args.add_option("rate", "HZ", "rate", "10");
  args.add_switch("json", "json");
  return args;
}

bool parse(CliArgs& args, std::vector<const char*> argv) {
  argv.insert(argv.begin(), "vpf-test");
  return args.parse(static_cast<int>(argv.size()), argv.data());
}

TEST(CliArgs, DefaultsAndGivenValues) {
  CliArgs args = make_args();
  ASSERT_TRUE(parse(args, {"--json"}));
  EXPECT_DOUBLE_EQ(args.get_double("rate"), 10.0);
  EXPECT_TRUE(args.get_switch("json"));
  CliArgs again = make_args();
  ASSERT_TRUE(parse(again, {"--rate", "2.5"}));
  EXPECT_DOUBLE_EQ(again.get_double("rate"), 2.5);
  CliArgs inline_value = make_args();
  ASSERT_TRUE(parse(inline_value, {"--rate=7"}));
  EXPECT_EQ(inline_value.get_int("rate"), 7);
}

TEST(CliArgs, UnknownOptionMissingValueAndStrayArgumentAreUsageErrors) {
  CliArgs a = make_args();
  EXPECT_THROW(parse(a, {"--bogus"}), UsageError);
  CliArgs b = make_args();
  EXPECT_THROW(parse(b, {"--rate"}), UsageError);
  CliArgs c = make_args();
  EXPECT_THROW(parse(c, {"stray"}), UsageError);
  CliArgs d = make_args();
  ASSERT_TRUE(parse(d, {"--rate", "fast"}));
  EXPECT_THROW(d.get_double("rate"), UsageError);
}

TEST(CliArgs, RepeatedOptionIsAUsageErrorNotASilentOverride) {
  CliArgs args = make_args();
  EXPECT_THROW(parse(args, {"--rate", "1", "--rate", "2"}), UsageError);
}

TEST(CliArgs, UnknownOptionIsNamed) {
  CliArgs args = make_args();
  try {
    parse(args, {"--json", "--bogus=3"});
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "unknown option '--bogus'");  // run_command adds "(see 'CMD --help')"
  }
}

std::string write_config(const std::string& name, const std::string& text) {
  const std::string file = ::testing::TempDir() + "vpf_cli_" + name + ".conf";
  std::ofstream(file) << text;
  return file;
}

TEST(CliArgs, ConfigFileGivesOptionsAndTheCommandLineWins) {
  const std::string file =
      write_config("good", "# a comment\nrate = 3.5\njson = true\n\n--label=from file\nbatch_size = 16\n");
  CliArgs args = make_args();
  args.add_option("label", "TEXT", "label");
  args.add_option("batch-size", "N", "batch", "32");
  ASSERT_TRUE(parse(args, {"--config", file.c_str(), "--label", "cli"}));
  EXPECT_DOUBLE_EQ(args.get_double("rate"), 3.5);
  EXPECT_TRUE(args.get_switch("json"));
  EXPECT_EQ(args.get("label"), "cli");
  EXPECT_EQ(args.get_int("batch-size"), 16) << "checkpoint-style underscores name the dashed option";
  EXPECT_TRUE(args.has("rate"));
  const std::vector<std::string> given = args.given_names();
  EXPECT_NE(std::find(given.begin(), given.end(), "rate"), given.end()) << "passed on like a given option";
  const std::string off = write_config("off", "json = false\n");
  CliArgs switched_off = make_args();
  ASSERT_TRUE(parse(switched_off, {"--config", off.c_str()}));
  EXPECT_FALSE(switched_off.get_switch("json"));
}

TEST(CliArgs, ABadConfigFileIsOneErrorNamingFileAndLine) {
  const std::vector<std::pair<std::string, std::string>> bad = {{"unknown", "rate = 1\nspeed = 2\n"},
                                                                {"twice", "rate = 1\nrate = 2\n"},
                                                                {"novalue", "rate =\n"},
                                                                {"noequals", "rate 1\n"},
                                                                {"switch", "json = maybe\n"},
                                                                {"nested", "config = other.conf\n"}};
  for (const auto& [name, text] : bad) {
    const std::string file = write_config(name, text);
    CliArgs args = make_args();
    try {
      parse(args, {"--config", file.c_str()});
      ADD_FAILURE() << name << ": no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(file + ":"), std::string::npos) << e.what();
    }
  }
  CliArgs missing = make_args();
  EXPECT_THROW(parse(missing, {"--config", "/nonexistent/x.conf"}), InputError);
}

TEST(CliArgs, PrintConfigWritesWhatConfigReadsBack) {
  CliArgs args = make_args();
  testing::internal::CaptureStdout();
  EXPECT_FALSE(parse(args, {"--rate", "4", "--print-config"}));
  const std::string text = testing::internal::GetCapturedStdout();
  EXPECT_NE(text.find("rate = 4\n"), std::string::npos) << text;
  EXPECT_NE(text.find("json = false\n"), std::string::npos) << text;
  const std::string file = write_config("printed", text);
  CliArgs again = make_args();
  ASSERT_TRUE(parse(again, {"--config", file.c_str()}));
  EXPECT_DOUBLE_EQ(again.get_double("rate"), 4.0);
}

TEST(CliArgs, RangesAndExclusiveOptionsAreCheckedWhereverTheValueCameFrom) {
  CliArgs args = make_args();
  args.add_switch("all", "all");
  args.add_option("topics", "LIST", "topics");
  args.set_range("rate", 0, 100);
  args.set_exclusive({"all", "topics"});
  EXPECT_THROW(parse(args, {"--rate", "101"}), UsageError);
  CliArgs ok = make_args();
  ok.set_range("rate", 0, 100);
  EXPECT_TRUE(parse(ok, {"--rate", "100"}));
  CliArgs both = make_args();
  both.add_switch("all", "all");
  both.add_option("topics", "LIST", "topics");
  both.set_exclusive({"all", "topics"});
  const std::string file = write_config("exclusive", "all = true\n");
  try {
    parse(both, {"--config", file.c_str(), "--topics", "a"});
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "give --all or --topics, not both");
  }
  CliArgs ranged_file = make_args();
  ranged_file.set_range("rate", 0, 100);
  const std::string high = write_config("high", "rate = 1000\n");
  EXPECT_THROW(parse(ranged_file, {"--config", high.c_str()}), UsageError);
}

TEST(CliArgs, DoubleDashEndsOptionsAndAliasesAreOneOption) {
  CliArgs args("vpf test", "a test command");
  args.add_option("output,o", "FILE", "output");
  args.allow_positionals("FILE...", 0, 5);
  ASSERT_TRUE(parse(args, {"-o", "x.mcap", "--", "--not-an-option", "-o"}));
  EXPECT_EQ(args.get("output"), "x.mcap");
  EXPECT_EQ(args.positionals(), (std::vector<std::string>{"--not-an-option", "-o"}));
  CliArgs twice("vpf test", "a test command");
  twice.add_option("output,o", "FILE", "output");
  EXPECT_THROW(parse(twice, {"-o", "a", "--output", "b"}), UsageError) << "-o and --output are one option";
}

TEST(CliArgs, NegativeNumbersAreValues) {
  CliArgs args = make_args();
  ASSERT_TRUE(parse(args, {"--rate", "-2.5"}));
  EXPECT_DOUBLE_EQ(args.get_double("rate"), -2.5);
}

TEST(CliArgs, ShortHelpAndVersion) {
  CliArgs args = make_args();
  testing::internal::CaptureStdout();
  EXPECT_FALSE(parse(args, {"-h"}));
  EXPECT_NE(testing::internal::GetCapturedStdout().find("usage: vpf test"), std::string::npos);
  CliArgs version = make_args();
  testing::internal::CaptureStdout();
  EXPECT_FALSE(parse(version, {"--version"}));
  const std::string text = testing::internal::GetCapturedStdout();
  EXPECT_EQ(text.rfind("vpf 0.", 0), 0u) << text;
  EXPECT_NE(text.find("(git "), std::string::npos) << text;
}

TEST(CliArgs, HelpStopsParsing) {
  CliArgs args = make_args();
  testing::internal::CaptureStdout();
  EXPECT_FALSE(parse(args, {"--help"}));
  const std::string help = testing::internal::GetCapturedStdout();
  EXPECT_NE(help.find("--rate <HZ>"), std::string::npos);
  EXPECT_NE(help.find("[default: 10]"), std::string::npos);
}

TEST(DdsOptions, DomainIdRange) {
  EXPECT_EQ(parse_domain_id("0", "test"), 0u);
  EXPECT_EQ(parse_domain_id("232", "test"), 232u);
  EXPECT_THROW(parse_domain_id("233", "test"), UsageError);
  EXPECT_THROW(parse_domain_id("-1", "test"), UsageError);
  EXPECT_THROW(parse_domain_id("seven", "test"), UsageError);
}

}  // namespace
}  // namespace vpf

namespace vpf {
namespace {

TEST(CliArgs, PositionalsAndShortOptions) {
  CliArgs args("vpf test", "positional test");
  args.add_option("output,o", "FILE", "output");
  args.allow_positionals("IN [OUT]", 1, 2);
  std::vector<const char*> argv{"vpf-test", "in.mcap", "-o", "x.mcap", "out.mcap"};
  ASSERT_TRUE(args.parse(static_cast<int>(argv.size()), argv.data()));
  EXPECT_EQ(args.positionals(), (std::vector<std::string>{"in.mcap", "out.mcap"}));
  EXPECT_EQ(args.get("output"), "x.mcap");
  CliArgs none("vpf test", "positional test");
  none.allow_positionals("IN", 1, 1);
  std::vector<const char*> empty{"vpf-test"};
  EXPECT_THROW(none.parse(1, empty.data()), UsageError);
  CliArgs too_many("vpf test", "positional test");
  too_many.allow_positionals("IN", 1, 1);
  std::vector<const char*> three{"vpf-test", "a", "b"};
  EXPECT_THROW(too_many.parse(3, three.data()), UsageError);
}

}  // namespace
}  // namespace vpf
