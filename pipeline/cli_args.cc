#include "pipeline/cli_args.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "pipeline/errors.h"

namespace vpf {

CliArgs::CliArgs(std::string command, std::string summary)
    : command_(std::move(command)), summary_(std::move(summary)) {
  add_switch("help", "show this help and exit");
}

void CliArgs::add_option(const std::string& name, const std::string& value_name,
                         const std::string& help, const std::string& default_value) {
  order_.push_back(name);
  options_[name] = Option{value_name, help, default_value, std::nullopt};
}

void CliArgs::add_switch(const std::string& name, const std::string& help) {
  add_option(name, "", help, "");
}

bool CliArgs::parse(int argc, const char* const* argv) {
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    // "-o FILE": single-letter options may take one dash.
    const bool short_form = arg.size() == 2 && arg[0] == '-' && arg[1] != '-';
    if (arg.rfind("--", 0) != 0 && !short_form) {
      if (positionals_.size() >= max_positionals_) throw UsageError("unexpected argument '" + arg + "'");
      positionals_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(short_form ? 1 : 2);
    std::optional<std::string> inline_value;
    if (auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    auto it = options_.find(name);
    if (it == options_.end()) throw UsageError("unknown option '--" + name + "'");
    Option& opt = it->second;
    if (opt.value_name.empty()) {
      if (inline_value) throw UsageError("option '--" + name + "' takes no value");
      opt.given = "1";
    } else if (inline_value) {
      opt.given = *inline_value;
    } else {
      if (i + 1 >= argc) throw UsageError("option '--" + name + "' needs a value <" + opt.value_name + ">");
      opt.given = argv[++i];
    }
  }
  if (has("help")) {
    std::fputs(help_text().c_str(), stdout);
    return false;
  }
  if (positionals_.size() < min_positionals_) throw UsageError("missing argument: " + positional_usage_);
  return true;
}

void CliArgs::allow_positionals(const std::string& usage, size_t min_count, size_t max_count) {
  positional_usage_ = usage;
  min_positionals_ = min_count;
  max_positionals_ = max_count;
}

const CliArgs::Option& CliArgs::option(const std::string& name) const {
  auto it = options_.find(name);
  if (it == options_.end()) std::abort();  // a typo in the command's own code
  return it->second;
}

bool CliArgs::has(const std::string& name) const { return option(name).given.has_value(); }

std::string CliArgs::get(const std::string& name) const {
  const Option& opt = option(name);
  return opt.given.value_or(opt.default_value);
}

double CliArgs::get_double(const std::string& name) const {
  const std::string text = get(name);
  char* end = nullptr;
  errno = 0;
  double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(value))
    throw UsageError("option '--" + name + "' expects a number, got '" + text + "'");
  return value;
}

int64_t CliArgs::get_int(const std::string& name) const {
  const std::string text = get(name);
  char* end = nullptr;
  errno = 0;
  long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0)
    throw UsageError("option '--" + name + "' expects an integer, got '" + text + "'");
  return value;
}

uint64_t CliArgs::get_uint(const std::string& name) const {
  int64_t value = get_int(name);
  if (value < 0) throw UsageError("option '--" + name + "' must not be negative, got '" + get(name) + "'");
  return static_cast<uint64_t>(value);
}

bool CliArgs::get_switch(const std::string& name) const { return has(name); }

bool CliArgs::is_switch(const std::string& name) const { return option(name).value_name.empty(); }

std::string CliArgs::help_text() const {
  std::ostringstream out;
  out << "usage: " << command_ << (positional_usage_.empty() ? "" : " " + positional_usage_) << " [options]\n"
      << summary_ << "\n\noptions:\n";
  for (const auto& name : order_) {
    const Option& opt = options_.at(name);
    std::string left = (name.size() == 1 ? "  -" : "  --") + name + (opt.value_name.empty() ? "" : " <" + opt.value_name + ">");
    out << left;
    out << std::string(left.size() < 32 ? 32 - left.size() : 1, ' ') << opt.help;
    if (!opt.default_value.empty()) out << " [default: " << opt.default_value << "]";
    out << "\n";
  }
  return out.str();
}

}  // namespace vpf

namespace vpf {

std::vector<std::string> CliArgs::given_names() const {
  std::vector<std::string> given;
  for (const auto& name : order_)
    if (options_.at(name).given) given.push_back(name);
  return given;
}

}  // namespace vpf
