#pragma once
// Discovery without multicast: the participant becomes a client of one or more Fast DDS
// discovery servers (`fastdds discovery -i ID -l ADDRESS -p PORT`, package fastdds-tools)
// instead of announcing itself by multicast. The list's order gives each server's id, as
// in Fast DDS's ROS_DISCOVERY_SERVER: the first is `-i 0`, the second `-i 1`. A client
// that knows two servers keeps discovering while either one runs.

#include <cstdint>
#include <string>
#include <vector>

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

namespace vpf {

struct DiscoveryServer {
  std::string ipv4;       // dotted quad
  uint16_t port = 11811;  // Fast DDS's default server port
};

// "10.0.0.1:11811,10.0.0.2" (port optional). Throws UsageError naming `where` and the
// entry that is not an IPv4 address with an optional port.
std::vector<DiscoveryServer> parse_discovery_servers(const std::string& text, const std::string& where);
std::string discovery_servers_text(const std::vector<DiscoveryServer>& servers);

// Makes `qos` a discovery client of `servers` (server id = position).
void use_discovery_servers(const std::vector<DiscoveryServer>& servers,
                           eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace vpf
