#pragma once
// The command-line parser shared by every vpf command, on CLI11 (libcli11-dev). Options
// are declared once, with their help text; anything undeclared is a UsageError, so a typo
// never silently falls back to a default, and an option given twice is one too.
//
// What every command gets: -h/--help, --version (version and git revision), `--` (what
// follows is positional, even if it starts with a dash), --name=value, and aliases
// (add_option("output,o", ...) is --output and -o).

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace vpf {

class CliArgs {
 public:
  CliArgs(std::string command, std::string summary);
  ~CliArgs();
  CliArgs(CliArgs&&) noexcept;
  CliArgs& operator=(CliArgs&&) noexcept;

  // Declaration. `name` is the long name, optionally followed by aliases: "output,o".
  // `value_name` empty: a switch without a value.
  void add_option(const std::string& name, const std::string& value_name,
                  const std::string& help, const std::string& default_value = "");
  void add_switch(const std::string& name, const std::string& help);
  // Arguments without dashes (e.g. "vpf replay RUN.mcap"): between min and max of them.
  void allow_positionals(const std::string& usage, size_t min_count, size_t max_count);
  const std::vector<std::string>& positionals() const { return positionals_; }

  // Returns false when --help or --version was given (printed to stdout).
  // Throws UsageError for unknown options, missing values, repeated options, stray arguments.
  bool parse(int argc, const char* const* argv);

  bool has(const std::string& name) const;  // given on the command line
  std::string get(const std::string& name) const;  // given value or default
  double get_double(const std::string& name) const;
  int64_t get_int(const std::string& name) const;
  uint64_t get_uint(const std::string& name) const;
  bool get_switch(const std::string& name) const;
  bool is_switch(const std::string& name) const;  // declared with add_switch (takes no value)
  // The options given on the command line, in declaration order (to pass them on).
  std::vector<std::string> given_names() const;

  std::string help_text() const;
  const std::string& command() const { return command_; }

 private:
  struct Option {
    std::vector<std::string> aliases;
    std::string value_name;
    std::string help;
    std::string default_value;
    std::string value;  // CLI11 writes the given value here
    CLI::Option* cli = nullptr;
  };
  const Option& option(const std::string& name) const;

  std::string command_;
  std::string summary_;
  std::unique_ptr<CLI::App> app_;
  std::vector<std::string> order_;
  std::map<std::string, Option> options_;  // node-based: CLI11 keeps pointers to `value`
  std::string positional_usage_;
  size_t min_positionals_ = 0, max_positionals_ = 0;
  std::vector<std::string> positionals_;
};

}  // namespace vpf
