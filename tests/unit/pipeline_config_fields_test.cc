// One declaration per option: a field table gives a command's options, reads them back, and
// writes and reads the config text that checkpoints store.
#include "pipeline/config_fields.h"

#include <gtest/gtest.h>

namespace vpf {
namespace {

struct ToyConfig {
  int64_t epochs = 10;
  double rate = 0.5;
  bool normalise = true;
  std::string frame = "camera";
  uint64_t seed = 1;
  std::string note;  // added later: older texts lack it
};

const std::vector<ConfigField<ToyConfig>>& toy_fields() {
  static const std::vector<ConfigField<ToyConfig>> table = {
      {"epochs", "epochs", "N", "epochs", &ToyConfig::epochs, 1, 1000},
      {"rate", "rate", "R", "rate", &ToyConfig::rate, 0, 1},
      {"no-normalise", "normalise", "", "do not normalise", &ToyConfig::normalise, 0, 0, nullptr, false},
      {"frame", "frame", "camera|workbench", "frame", &ToyConfig::frame, 0, 0, "camera|workbench"},
      {"seed", "seed", "N", "seed", &ToyConfig::seed, 0, 1.8e19},
      {nullptr, "note", "", "", &ToyConfig::note, 0, 0, nullptr, true, "older"},
  };
  return table;
}

bool parse(CliArgs& args, std::vector<const char*> argv) {
  argv.insert(argv.begin(), "vpf-test");
  return args.parse(static_cast<int>(argv.size()), argv.data());
}

TEST(ConfigFields, OptionsComeFromTheTableWithTheStructsDefaults) {
  CliArgs args("vpf test", "t");
  add_field_options(args, toy_fields(), ToyConfig{});
  EXPECT_TRUE(args.declared("epochs"));
  EXPECT_FALSE(args.declared("note")) << "a text-only field has no flag";
  EXPECT_NE(args.help_text().find("[default: 0.5]"), std::string::npos) << args.help_text();
  ASSERT_TRUE(parse(args, {"--epochs", "20", "--no-normalise", "--frame", "workbench"}));
  ToyConfig c;
  read_field_options(args, toy_fields(), c);
  EXPECT_EQ(c.epochs, 20);
  EXPECT_FALSE(c.normalise);
  EXPECT_EQ(c.frame, "workbench");
  EXPECT_DOUBLE_EQ(c.rate, 0.5);
}

TEST(ConfigFields, OutOfRangeOrUnknownChoicesAreUsageErrorsNamingTheFlag) {
  for (const std::vector<const char*>& bad :
       {std::vector<const char*>{"--epochs", "0"}, {"--epochs", "2.5"}, {"--rate", "2"}, {"--frame", "tool"}}) {
    CliArgs args("vpf test", "t");
    add_field_options(args, toy_fields(), ToyConfig{});
    ASSERT_TRUE(parse(args, bad));
    ToyConfig c;
    try {
      read_field_options(args, toy_fields(), c);
      ADD_FAILURE() << bad[0] << " " << bad[1] << ": no error";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(bad[0]), std::string::npos) << e.what();
    }
  }
}

TEST(ConfigFields, TheConfigTextRoundTripsAndOlderTextsGetTheirLegacyValues) {
  ToyConfig c;
  c.epochs = 42;
  c.rate = 0.125;
  c.seed = 12345678901234567ull;
  c.note = "x";
  const std::string text = fields_text(toy_fields(), c, "# toy.");
  EXPECT_NE(text.find("# toy.epochs = 42\n"), std::string::npos) << text;
  ToyConfig back;
  const auto keys = read_fields_text(toy_fields(), "other line\n" + text, "ckpt", "# toy.", back);
  EXPECT_EQ(keys.size(), toy_fields().size());
  EXPECT_EQ(back.epochs, 42);
  EXPECT_DOUBLE_EQ(back.rate, 0.125);
  EXPECT_EQ(back.seed, 12345678901234567ull) << "64-bit seeds are not squeezed through a double";
  EXPECT_EQ(back.note, "x");
  ToyConfig older;
  read_fields_text(toy_fields(), "# toy.epochs = 3\n", "ckpt", "# toy.", older);
  EXPECT_EQ(older.note, "older");
  ToyConfig translated;
  read_fields_text(toy_fields(), "# toy.frame = 1\n", "ckpt", "# toy.", translated,
                   [](const std::string& key, const std::string& value) {
                     return key == "frame" && value == "1" ? std::string("workbench") : value;
                   });
  EXPECT_EQ(translated.frame, "workbench");
}

TEST(ConfigFields, ABadLineInAConfigTextNamesTheFileAndLine) {
  ToyConfig c;
  for (const char* bad : {"epochs = 0\n", "speed = 3\n", "frame = tool\n"}) {
    try {
      read_fields_text(toy_fields(), std::string("# comment\n") + bad, "run.ckpt", "", c);
      ADD_FAILURE() << bad << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("run.ckpt:2: ", 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace vpf
