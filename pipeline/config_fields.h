#pragma once
// One declaration per option (CleanRL's `Args` style): a table of a config struct's fields,
// each with its command-line flag, its key in the config text that checkpoints store, its
// help, its valid values and its member. From that one table come the options of a command
// (add_field_options), the config read from its command line (read_field_options), and the
// "key = value" text written into checkpoints and read back (fields_text, read_fields_text).

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "pipeline/cli_args.h"
#include "pipeline/errors.h"

namespace vpf {

template <class Config>
struct ConfigField {
  using Member =
      std::variant<int64_t Config::*, uint64_t Config::*, double Config::*, bool Config::*, std::string Config::*>;
  const char* flag;  // the command-line option; nullptr: config text only
  const char* key;   // in the config text
  const char* meta;  // value name in --help ("" for a switch)
  const char* help;
  Member member;
  double lo = 0, hi = 0;                  // numeric range (inclusive)
  const char* choices = nullptr;          // text: "a|b|c"; nullptr = any text
  bool when_given = true;                 // a switch sets its bool to this
  const char* legacy = nullptr;           // the value before the key existed (older checkpoints)
  bool shared = false;                    // the other half of a combined command has it too (hybrid)
  const char* command_default = nullptr;  // the command line's default, where it differs from the struct's
};

inline std::string field_number_text(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.15g", v);
  return text;
}

template <class Config>
bool is_switch_field(const ConfigField<Config>& f) {
  return std::holds_alternative<bool Config::*>(f.member);
}

// A field's value as text (help defaults, config text).
template <class Config>
std::string field_text(const ConfigField<Config>& f, const Config& c) {
  return std::visit(
      [&](auto member) -> std::string {
        using T = std::decay_t<decltype(c.*member)>;
        if constexpr (std::is_same_v<T, std::string>)
          return c.*member;
        else if constexpr (std::is_same_v<T, bool>)
          return (c.*member) ? "1" : "0";
        else if constexpr (std::is_same_v<T, double>)
          return field_number_text(c.*member);
        else
          return std::to_string(c.*member);
      },
      f.member);
}

// Sets a field from text; `fail(why)` throws the caller's error (UsageError for a flag,
// InputError for a file line).
template <class Config, class Fail>
void set_field(const ConfigField<Config>& f, Config& c, const std::string& value, Fail fail) {
  std::visit(
      [&](auto member) {
        using T = std::decay_t<decltype(c.*member)>;
        if constexpr (std::is_same_v<T, std::string>) {
          if (f.choices && (std::string("|") + f.choices + "|").find("|" + value + "|") == std::string::npos)
            fail(std::string("must be one of ") + f.choices + "; got '" + value + "'");
          c.*member = value;
        } else if constexpr (std::is_same_v<T, bool>) {
          if (value != "0" && value != "1") fail("must be 0 or 1; got '" + value + "'");
          c.*member = value == "1";
        } else {
          char* end = nullptr;
          const double v = std::strtod(value.c_str(), &end);
          const bool integral = !std::is_same_v<T, double>;
          if (value.empty() || *end != '\0' || !(v >= f.lo && v <= f.hi) || (integral && std::floor(v) != v))
            fail("must be " + std::string(integral ? "an integer" : "a number") + " in [" + field_number_text(f.lo) +
                 ", " + field_number_text(f.hi) + "]; got '" + value + "'");
          if constexpr (std::is_same_v<T, uint64_t>)
            c.*member = std::strtoull(value.c_str(), nullptr, 10);
          else
            c.*member = static_cast<T>(v);
        }
      },
      f.member);
}

// The table's options, with the defaults of `defaults`.
template <class Config>
void add_field_options(CliArgs& args, const std::vector<ConfigField<Config>>& fields, const Config& defaults) {
  for (const auto& f : fields) {
    if (!f.flag) continue;
    if (is_switch_field(f))
      args.add_switch(f.flag, f.help);
    else
      args.add_option(f.flag, f.meta, f.help, f.command_default ? f.command_default : field_text(f, defaults));
  }
}

// The table's options as given (or defaulted) on the command line; UsageError names the flag.
template <class Config>
void read_field_options(const CliArgs& args, const std::vector<ConfigField<Config>>& fields, Config& c) {
  for (const auto& f : fields) {
    if (!f.flag) continue;
    if (is_switch_field(f)) {
      if (args.get_switch(f.flag)) c.*std::get<bool Config::*>(f.member) = f.when_given;
    } else {
      set_field(f, c, args.get(f.flag),
                [&](const std::string& why) { throw UsageError(std::string("option '--") + f.flag + "' " + why); });
    }
  }
}

// "PREFIX key = value" lines, in table order.
template <class Config>
std::string fields_text(const std::vector<ConfigField<Config>>& fields, const Config& c, const std::string& prefix) {
  std::ostringstream out;
  for (const auto& f : fields) out << prefix << f.key << " = " << field_text(f, c) << "\n";
  return out.str();
}

// Reads the "PREFIX key = value" lines of `text` into `c`: with a prefix, other lines are
// skipped; without one, "#" lines are skipped and anything else unknown is refused. Keys
// missing from the text keep their `legacy` value, or Config's default. `older_value` may
// rewrite a value an older version stored. `where` names the file in InputErrors. Returns
// the keys read.
using OlderValue = std::function<std::string(const std::string& key, const std::string& value)>;
template <class Config>
std::vector<std::string> read_fields_text(const std::vector<ConfigField<Config>>& fields, const std::string& text,
                                          const std::string& where, const std::string& prefix, Config& c,
                                          const OlderValue& older_value = {}) {
  std::map<std::string, const ConfigField<Config>*> by_key;
  for (const auto& f : fields) {
    by_key[f.key] = &f;
    if (f.legacy) set_field(f, c, f.legacy, [](const std::string&) {});
  }
  std::vector<std::string> read;
  std::istringstream in(text);
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    const std::string at = where + ":" + std::to_string(line_no) + ": ";
    if (line.empty() || line.rfind(prefix, 0) != 0 || (prefix.empty() && line[0] == '#')) continue;
    const size_t eq = line.find(" = ");
    const std::string key = eq == std::string::npos ? "" : line.substr(prefix.size(), eq - prefix.size());
    const auto field = by_key.find(key);
    if (field == by_key.end()) throw InputError(at + "unknown config line '" + line + "'");
    const std::string value = older_value ? older_value(key, line.substr(eq + 3)) : line.substr(eq + 3);
    set_field(*field->second, c, value, [&](const std::string& why) { throw InputError(at + "'" + key + "' " + why); });
    read.push_back(key);
  }
  return read;
}

}  // namespace vpf
