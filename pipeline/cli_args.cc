#include "pipeline/cli_args.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include <CLI/CLI.hpp>

#include "pipeline/demand.h"
#include "pipeline/errors.h"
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
  options_["help"] = Option{{"help", "h"}, "", "show this help and exit", "", "", nullptr};
  options_["version"] = Option{{"version"}, "", "print the version and git revision, and exit", "", "", nullptr};
}

CliArgs::~CliArgs() = default;
CliArgs::CliArgs(CliArgs&&) noexcept = default;
CliArgs& CliArgs::operator=(CliArgs&&) noexcept = default;

void CliArgs::add_option(const std::string& names, const std::string& value_name, const std::string& help,
                         const std::string& default_value) {
  const std::vector<std::string> aliases = split_names(names);
  VPF_DEMAND(!aliases.empty() && !options_.count(aliases.front()), "each option is declared once, with a name");
  order_.push_back(aliases.front());
  Option& opt = options_[aliases.front()];
  opt = Option{aliases, value_name, help, default_value, "", nullptr};
  if (value_name.empty()) {
    opt.cli = app_->add_flag(cli11_names(aliases), help);
  } else {
    opt.cli = app_->add_option(cli11_names(aliases), opt.value, help);
    opt.cli->type_name(value_name);
  }
  opt.cli->multi_option_policy(CLI::MultiOptionPolicy::Throw);
}

void CliArgs::add_switch(const std::string& name, const std::string& help) { add_option(name, "", help, ""); }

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
    if (extra.size() > 1 && extra[0] == '-')
      throw UsageError("unknown option '" + extra.substr(0, extra.find('=')) + "' (see " + command_ + " --help)");
    throw UsageError("unexpected argument '" + extra + "'");
  }
  if (positionals_.size() < min_positionals_) throw UsageError("missing argument: " + positional_usage_);
  return true;
}

const CliArgs::Option& CliArgs::option(const std::string& name) const {
  auto it = options_.find(name);
  VPF_DEMAND(it != options_.end(), "a command reads only the options it declared");
  return it->second;
}

bool CliArgs::has(const std::string& name) const {
  const Option& opt = option(name);
  return opt.cli != nullptr && opt.cli->count() > 0;
}

std::string CliArgs::get(const std::string& name) const {
  const Option& opt = option(name);
  if (!has(name)) return opt.default_value;
  return opt.value_name.empty() ? "1" : opt.value;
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
  out << "usage: " << command_ << " [options]" << (positional_usage_.empty() ? "" : " [--] " + positional_usage_) << "\n"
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
