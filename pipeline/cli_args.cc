#include "pipeline/cli_args.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "pipeline/demand.h"
#include "pipeline/errors.h"
#include "pipeline/log.h"
#include "pipeline/version.h"

namespace vpf {
namespace {

std::vector<std::string> split_names(const std::string& names) {
  std::vector<std::string> out;
  std::stringstream in(names);
  for (std::string name; std::getline(in, name, ',');)
    if (!name.empty()) out.push_back(name);
  return out;
}

std::string dashed(const std::string& name) { return (name.size() == 1 ? "-" : "--") + name; }

std::string trimmed(const std::string& text) {
  const size_t first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

// A switch's value in a config file.
std::optional<bool> switch_value(const std::string& text) {
  if (text == "1" || text == "true" || text == "yes" || text == "on") return true;
  if (text == "0" || text == "false" || text == "no" || text == "off") return false;
  return std::nullopt;
}

constexpr const char* kConfigHelp = "read options from FILE: \"name = value\" lines, # comments; the command line wins";

// CLI11's name list: "--output,-o".
std::string cli11_names(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ",") + dashed(name);
  return out;
}

}  // namespace

CliArgs::CliArgs(std::string command, std::string summary)
    : command_(std::move(command)), summary_(std::move(summary)), app_(std::make_unique<CLI::App>(summary_, command_)) {
  // --help and --version are CLI11's; they are listed in our own help text.
  app_->set_help_flag("-h,--help", "show this help and exit");
  app_->set_version_flag("--version", vpf_version_text(), "print the version and git revision, and exit");
  app_->allow_extras();  // undeclared arguments are named by parse(), in vpf's words
  order_ = {"help", "version"};
  options_["help"] = Option{{"help", "h"}, "", "show this help and exit", "", "", nullptr, {}, {}};
  options_["version"] =
      Option{{"version"}, "", "print the version and git revision, and exit", "", "", nullptr, {}, {}};
  add_option("config", "FILE", kConfigHelp);
  add_switch("print-config", "print every option's value in --config's format, and exit");
  add_switch("verbose", "debug log lines, and Fast DDS's own warnings and notes");
}

CliArgs::~CliArgs() = default;
CliArgs::CliArgs(CliArgs&&) noexcept = default;
CliArgs& CliArgs::operator=(CliArgs&&) noexcept = default;

void CliArgs::add_option(const std::string& names, const std::string& value_name, const std::string& help,
                         const std::string& default_value) {
  const std::vector<std::string> aliases = split_names(names);
  VPF_DEMAND(!aliases.empty(), "each option has a name");
  if (aliases.front() == "config" && options_.count("config")) {  // the command's own --config
    app_->remove_option(options_["config"].cli);
    options_.erase("config");
    order_.erase(std::find(order_.begin(), order_.end(), "config"));
  }
  VPF_DEMAND(!options_.count(aliases.front()), "each option is declared once");
  order_.push_back(aliases.front());
  Option& opt = options_[aliases.front()];
  opt = Option{aliases, value_name, help, default_value, "", nullptr, {}, {}};
  if (value_name.empty()) {
    opt.cli = app_->add_flag(cli11_names(aliases), help);
  } else {
    opt.cli = app_->add_option(cli11_names(aliases), opt.value, help);
    opt.cli->type_name(value_name);
  }
  opt.cli->multi_option_policy(CLI::MultiOptionPolicy::Throw);
}

void CliArgs::add_switch(const std::string& name, const std::string& help) { add_option(name, "", help, ""); }

void CliArgs::set_range(const std::string& name, double lo, double hi) {
  VPF_DEMAND(options_.count(name) && !options_[name].value_name.empty(), "a range is set on a declared option");
  options_[name].range = std::make_pair(lo, hi);
}

void CliArgs::set_exclusive(const std::vector<std::string>& names) {
  for (const auto& name : names) VPF_DEMAND(options_.count(name), "exclusive options are declared");
  exclusive_.push_back(names);
}

void CliArgs::allow_positionals(const std::string& usage, size_t min_count, size_t max_count) {
  positional_usage_ = usage;
  min_positionals_ = min_count;
  max_positionals_ = max_count;
}

bool CliArgs::parse(int argc, const char* const* argv) {
  if (max_positionals_ > 0)
    app_->add_option("positionals", positionals_, positional_usage_)->expected(0, static_cast<int>(max_positionals_));
  try {
    app_->parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(help_text().c_str(), stdout);
    return false;
  } catch (const CLI::CallForVersion&) {
    std::printf("%s\n", vpf_version_text().c_str());
    return false;
  } catch (const CLI::ParseError& e) {  // a missing value, an option given twice
    throw UsageError(e.what());
  }
  for (const std::string& extra : app_->remaining()) {
    if (extra == "--") continue;  // CLI11 2.1 lists the end-of-options mark among the extras
    if (extra.size() > 1 && extra[0] == '-') {
      const std::string name = extra.substr(0, extra.find('='));
      const auto hint = hints_.find(name.substr(name.find_first_not_of('-')));
      throw UsageError("unknown option '" + name + "'" + (hint == hints_.end() ? "" : ": " + hint->second));
    }
    throw UsageError("unexpected argument '" + extra + "'");
  }
  if (positionals_.size() < min_positionals_) throw UsageError("missing argument: " + positional_usage_);
  if (options_.count("config") && options_.at("config").help == kConfigHelp && has("config"))
    read_config_file(get("config"));
  check_ranges_and_exclusions();
  set_log_command(command_);
  if (declared("verbose") && get_switch("verbose"))
    set_log_level(LogLevel::debug);
  else if (declared("quiet") && get_switch("quiet"))
    set_log_level(LogLevel::warning);
  if (options_.count("print-config") && get_switch("print-config")) {
    std::fputs(config_text().c_str(), stdout);
    return false;
  }
  return true;
}

CliArgs::Option* CliArgs::find_alias(const std::string& name) {
  for (auto& [key, opt] : options_)
    for (const auto& alias : opt.aliases)
      if (alias == name) return &opt;
  return nullptr;
}

void CliArgs::read_config_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot read the --config file");
  std::map<std::string, int> seen;  // option -> line
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    const std::string at = file + ":" + std::to_string(line_no) + ": ";
    const std::string text = trimmed(line);
    if (text.empty() || text[0] == '#') continue;
    const size_t eq = text.find('=');
    if (eq == std::string::npos) throw InputError(at + "expected 'name = value', got '" + text + "'");
    std::string name = trimmed(text.substr(0, eq));
    const std::string value = trimmed(text.substr(eq + 1));
    if (name.rfind("--", 0) == 0) name = name.substr(2);
    std::replace(name.begin(), name.end(), '_', '-');
    Option* opt = find_alias(name);
    if (!opt || name == "help" || name == "version" || name == "config" || name == "print-config")
      throw InputError(at + "'" + name + "' is not an option of " + command_ + " (see " + command_ + " --help)");
    const std::string& key = opt->aliases.front();
    if (seen.count(key))
      throw InputError(at + "'" + key + "' is given twice (line " + std::to_string(seen[key]) + " too)");
    seen[key] = line_no;
    if (opt->value_name.empty() && !switch_value(value))
      throw InputError(at + "'" + key + "' is a switch: true or false, got '" + value + "'");
    if (!opt->value_name.empty() && value.empty()) throw InputError(at + "'" + key + "' has no value");
    if (opt->cli->count() > 0) continue;  // the command line wins
    opt->from_file = value;
  }
}

void CliArgs::check_ranges_and_exclusions() const {
  for (const auto& name : order_) {
    const Option& opt = options_.at(name);
    if (!opt.range || !has(name)) continue;
    const double value = get_double(name);
    if (value < opt.range->first || value > opt.range->second) {
      char range[96];
      std::snprintf(range, sizeof range, "%.10g..%.10g", opt.range->first, opt.range->second);
      throw UsageError("option '--" + name + "' must be in " + range + ", got '" + get(name) + "'");
    }
  }
  for (const auto& group : exclusive_) {
    std::vector<std::string> given;
    for (const auto& name : group)
      if (has(name)) given.push_back("--" + name);
    if (given.size() > 1) throw UsageError("give " + given[0] + " or " + given[1] + ", not both");
  }
}

std::string CliArgs::config_text() const {
  std::ostringstream out;
  out << "# " << command_ << " options (" << vpf_version_text() << "); read back with --config FILE\n";
  for (const auto& name : order_) {
    if (name == "help" || name == "version" || name == "config" || name == "print-config" || name == "verbose")
      continue;
    const Option& opt = options_.at(name);
    if (opt.value_name.empty())
      out << name << " = " << (get_switch(name) ? "true" : "false") << "\n";
    else if (has(name) || !opt.default_value.empty())
      out << name << " = " << get(name) << "\n";
    else
      out << "# " << name << " = (not set)\n";
  }
  return out.str();
}

const CliArgs::Option& CliArgs::option(const std::string& name) const {
  auto it = options_.find(name);
  VPF_DEMAND(it != options_.end(), "a command reads only the options it declared");
  return it->second;
}

bool CliArgs::has(const std::string& name) const {
  const Option& opt = option(name);
  if (opt.cli != nullptr && opt.cli->count() > 0) return true;
  if (!opt.from_file) return false;
  return !opt.value_name.empty() || switch_value(*opt.from_file).value_or(false);
}

std::string CliArgs::get(const std::string& name) const {
  const Option& opt = option(name);
  if (!has(name)) return opt.default_value;
  if (opt.value_name.empty()) return "1";
  return opt.cli->count() > 0 ? opt.value : *opt.from_file;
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

std::vector<std::string> CliArgs::given_names() const {
  std::vector<std::string> given;
  for (const auto& name : order_)
    if (has(name)) given.push_back(name);
  return given;
}

std::string CliArgs::help_text() const {
  std::ostringstream out;
  out << "usage: " << command_ << " [options]" << (positional_usage_.empty() ? "" : " [--] " + positional_usage_)
      << "\n"
      << summary_ << "\n\noptions:\n";
  for (const auto& name : order_) {
    const Option& opt = options_.at(name);
    std::string left = " ";
    // Short aliases first, as is usual: "  -o, --output <RUN.mcap>".
    for (const auto& alias : opt.aliases)
      if (alias.size() == 1) left += " " + dashed(alias) + ",";
    for (const auto& alias : opt.aliases)
      if (alias.size() > 1) left += " " + dashed(alias) + ",";
    left.pop_back();
    if (!opt.value_name.empty()) left += " <" + opt.value_name + ">";
    out << left;
    out << std::string(left.size() < 32 ? 32 - left.size() : 1, ' ') << opt.help;
    if (!opt.default_value.empty()) out << " [default: " << opt.default_value << "]";
    out << "\n";
  }
  return out.str();
}

}  // namespace vpf
