#pragma once
// The command-line parser shared by every vpf command, on CLI11 (libcli11-dev). Options
// are declared once, with their help text; anything undeclared is a UsageError, so a typo
// never silently falls back to a default, and an option given twice is one too.
//
// What every command gets: -h/--help, --version (version and git revision), `--` (what
// follows is positional, even if it starts with a dash), --name=value, aliases
// (add_option("output,o", ...) is --output and -o), and options from a file:
//   --config FILE     "name = value" lines (# comments; a name may use _ for -, as the
//                     config text checkpoints store does); the command line wins over the file
//   --print-config    every option's effective value in that format, then exit
//   --verbose         debug log lines and Fast DDS's warnings (pipeline/log.h); a command's
//                     own --quiet, where it has one, also quiets its info log lines
// A command that has a --config of its own (the gateway's YAML) declares it, and the
// built-in one makes way.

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
  void add_option(const std::string& name, const std::string& value_name, const std::string& help,
                  const std::string& default_value = "");
  void add_switch(const std::string& name, const std::string& help);
  // Checked by parse(): a numeric option's inclusive range, and options that exclude each other.
  void set_range(const std::string& name, double lo, double hi);
  void set_exclusive(const std::vector<std::string>& names);
  // What to say when `name` is given but not declared ("give --runs N"): a kinder error.
  void hint_unknown(const std::string& name, const std::string& hint) { hints_[name] = hint; }
  // Arguments without dashes (e.g. "vpf replay RUN.mcap"): between min and max of them.
  void allow_positionals(const std::string& usage, size_t min_count, size_t max_count);
  const std::vector<std::string>& positionals() const { return positionals_; }

  // Returns false when --help, --version or --print-config was given (printed to stdout).
  // Throws UsageError for unknown options, missing values, repeated options, stray arguments,
  // values out of range and excluded pairs; InputError for a bad --config file (FILE:LINE).
  bool parse(int argc, const char* const* argv);

  bool declared(const std::string& name) const { return options_.count(name) > 0; }
  bool has(const std::string& name) const;         // given on the command line or in --config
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
    std::optional<std::string> from_file;  // set by --config, unless the command line gave it
    std::optional<std::pair<double, double>> range;
  };
  const Option& option(const std::string& name) const;
  Option* find_alias(const std::string& name);
  void read_config_file(const std::string& file);
  void check_ranges_and_exclusions() const;
  std::string config_text() const;

  std::string command_;
  std::string summary_;
  std::unique_ptr<CLI::App> app_;
  std::vector<std::string> order_;
  std::map<std::string, Option> options_;  // node-based: CLI11 keeps pointers to `value`
  std::string positional_usage_;
  size_t min_positionals_ = 0, max_positionals_ = 0;
  std::vector<std::string> positionals_;
  std::vector<std::vector<std::string>> exclusive_;
  std::map<std::string, std::string> hints_;  // undeclared option -> what to do instead
};

}  // namespace vpf
