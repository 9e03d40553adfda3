#include "pipeline/cpu_features.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "pipeline/errors.h"

namespace vpf {
namespace {

constexpr const char* kMaskVariable = "VPF_CPU_FEATURES";

std::string mask_from_environment() {
  const char* mask = std::getenv(kMaskVariable);
  return mask ? mask : "";
}

std::string read_cpuinfo() {
  std::ifstream in("/proc/cpuinfo");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Decided once per process: the CPU does not change, and the variable is read at start.
const std::set<std::string>& this_cpus_flags() {
  static const std::set<std::string> flags = visible_cpu_flags(read_cpuinfo(), mask_from_environment());
  return flags;
}

bool is_flag_name(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

}  // namespace

std::set<std::string> parse_cpu_feature_mask(const std::string& mask) {
  std::set<std::string> hidden;
  std::string entries = mask;
  for (char& c : entries)
    if (c == ',') c = ' ';
  std::istringstream in(entries);
  for (std::string entry; in >> entry;) {
    if (entry[0] != '-' || !is_flag_name(entry.substr(1)))
      throw UsageError(std::string(kMaskVariable) + ": '" + entry +
                       "' is not '-FLAG' with FLAG a /proc/cpuinfo flag name (e.g. -avx512_bf16)");
    hidden.insert(entry.substr(1));
  }
  return hidden;
}

std::set<std::string> visible_cpu_flags(const std::string& cpuinfo_text, const std::string& mask) {
  const std::set<std::string> hidden = parse_cpu_feature_mask(mask);
  std::set<std::string> flags;
  std::istringstream lines(cpuinfo_text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("flags", 0) != 0) continue;
    std::istringstream names(line.substr(line.find(':') + 1));
    for (std::string flag; names >> flag;)
      if (!hidden.count(flag)) flags.insert(flag);
    break;  // the first CPU's flags speak for all
  }
  return flags;
}

bool cpu_has_native_bf16(const std::set<std::string>& flags) {
  return flags.count("avx512_bf16") || flags.count("amx_bf16");
}

bool cpu_has_native_bf16() { return cpu_has_native_bf16(this_cpus_flags()); }

std::string native_bf16_reason() {
  const std::set<std::string>& flags = this_cpus_flags();
  if (flags.count("avx512_bf16")) return "this CPU has avx512_bf16";
  if (flags.count("amx_bf16")) return "this CPU has amx_bf16";
  const std::string mask = mask_from_environment();
  return "no avx512_bf16 or amx_bf16 flag in /proc/cpuinfo" +
         (mask.empty() ? std::string() : " (" + std::string(kMaskVariable) + "=" + mask + ")");
}

std::string emulated_bf16_warning() {
  return "bf16 training requested, but " + native_bf16_reason() + ": libtorch emulates bfloat16 here, measured " +
         std::to_string(static_cast<int>(kEmulatedBf16Slowdown)) +
         "x slower than fp32 (docs/cpu.md); --precision auto (the default) or fp32 trains at full speed";
}

double stolen_cpu_ms() {
  std::ifstream in("/proc/stat");
  std::string cpu;
  double user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0, steal = 0;
  in >> cpu >> user >> nice >> system >> idle >> iowait >> irq >> softirq >> steal;
  return in && cpu == "cpu" ? steal * 1000.0 / static_cast<double>(sysconf(_SC_CLK_TCK)) : 0.0;
}

}  // namespace vpf
