#pragma once
// Which DDS world a process joins: domain id, participant profile, profile file.
// Resolution order for each: command-line flag, then environment, then default.
//   --domain N            VPF_DOMAIN            0           (0..232: Fast DDS refuses more)
//   --dds-profile NAME    VPF_DDS_PROFILE       vpf_local   (shared memory, host only)
//   --dds-profiles FILE   VPF_DDS_PROFILES      extra profiles, loaded after this build's
//                                               vpf_dds_profiles.xml (e.g. DDS Security participants)
//   --discovery-servers   VPF_DISCOVERY_SERVERS none: multicast discovery. IPV4[:PORT],...: a
//                                               client of those Fast DDS discovery servers

#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/discovery_servers.h"

namespace vpf {

class CliArgs;

struct DdsOptions {
  uint32_t domain_id = 0;
  std::string participant_profile = "vpf_local";
  std::string profiles_file;  // resolved path
  std::string participant_name = "vpf";
  std::vector<DiscoveryServer> discovery_servers;  // empty: the profile's own discovery
};

constexpr uint32_t kMaxDomainId = 232;

void add_dds_options(CliArgs& args);
DdsOptions dds_options_from(const CliArgs& args, const std::string& participant_name);
uint32_t parse_domain_id(const std::string& text, const std::string& where);
std::string default_profiles_file();

}  // namespace vpf
