#pragma once
// A small, strict command-line parser shared by every vpf sub-command.
// Options are declared with their help text; anything undeclared is a UsageError,
// so a typo never silently falls back to a default.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vpf {

class CliArgs {
 public:
  CliArgs(std::string command, std::string summary);

  // Declaration. `value_name` empty: a switch without a value.
  void add_option(const std::string& name, const std::string& value_name,
                  const std::string& help, const std::string& default_value = "");
  void add_switch(const std::string& name, const std::string& help);
  // Arguments without dashes (e.g. "vpf replay RUN.mcap"): between min and max of them.
  void allow_positionals(const std::string& usage, size_t min_count, size_t max_count);
  const std::vector<std::string>& positionals() const { return positionals_; }

  // Returns false when --help was given (help is printed to stdout).
  // Throws UsageError for unknown options, missing values, stray arguments.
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
    std::string value_name;
    std::string help;
    std::string default_value;
    std::optional<std::string> given;
  };
  const Option& option(const std::string& name) const;

  std::string command_;
  std::string summary_;
  std::vector<std::string> order_;
  std::map<std::string, Option> options_;
  std::string positional_usage_;
  size_t min_positionals_ = 0, max_positionals_ = 0;
  std::vector<std::string> positionals_;
};

}  // namespace vpf
