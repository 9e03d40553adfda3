#include "pipeline/dds_options.h"

#include <cstdlib>
#include <filesystem>

#include "pipeline/cli_args.h"
#include "pipeline/data_paths.h"
#include "pipeline/errors.h"

namespace vpf {
namespace {

std::string env_or(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return value && *value ? std::string(value) : fallback;
}

}  // namespace

void add_dds_options(CliArgs& args) {
  args.add_option("domain", "N", "DDS domain id, 0-232 (env VPF_DOMAIN)", "");
  args.add_option("dds-profile", "NAME",
                  "participant profile: vpf_local (host only) or vpf_network (env VPF_DDS_PROFILE)", "");
  args.add_option("dds-profiles", "FILE", "DDS profile XML file (env VPF_DDS_PROFILES)", "");
  args.add_option("discovery-servers", "IP[:PORT],...",
                  "find participants through these Fast DDS discovery servers, not multicast; needs a UDP "
                  "profile (env VPF_DISCOVERY_SERVERS)",
                  "");
}

uint32_t parse_domain_id(const std::string& text, const std::string& where) {
  char* end = nullptr;
  long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || value < 0 || value > static_cast<long>(kMaxDomainId))
    throw UsageError(where + ": domain id must be an integer 0-232, got '" + text + "'");
  return static_cast<uint32_t>(value);
}

std::string default_profiles_file() { return data_file("profiles/vpf_dds_profiles.xml"); }

DdsOptions dds_options_from(const CliArgs& args, const std::string& participant_name) {
  DdsOptions options;
  options.participant_name = participant_name;
  if (args.has("domain")) {
    options.domain_id = parse_domain_id(args.get("domain"), "--domain");
  } else if (const char* env = std::getenv("VPF_DOMAIN"); env && *env) {
    options.domain_id = parse_domain_id(env, "VPF_DOMAIN");
  }
  options.participant_profile =
      args.has("dds-profile") ? args.get("dds-profile") : env_or("VPF_DDS_PROFILE", "vpf_local");
  options.profiles_file =
      args.has("dds-profiles") ? args.get("dds-profiles") : env_or("VPF_DDS_PROFILES", default_profiles_file());
  if (args.has("discovery-servers"))
    options.discovery_servers = parse_discovery_servers(args.get("discovery-servers"), "--discovery-servers");
  else
    options.discovery_servers = parse_discovery_servers(env_or("VPF_DISCOVERY_SERVERS", ""), "VPF_DISCOVERY_SERVERS");
  if (!std::filesystem::is_regular_file(options.profiles_file))
    throw InputError("DDS profile file '" + options.profiles_file + "' does not exist");
  return options;
}

}  // namespace vpf
