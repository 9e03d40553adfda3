#include "pipeline/discovery_servers.h"

#include <arpa/inet.h>

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "pipeline/errors.h"

namespace vpf {

namespace rtps = eprosima::fastrtps::rtps;

namespace {

DiscoveryServer parse_one(const std::string& entry, const std::string& where) {
  const auto bad = [&](const std::string& why) {
    return UsageError(where + ": discovery server '" + entry + "' " + why +
                      " (expected IPV4[:PORT], e.g. 10.0.0.5:11811)");
  };
  DiscoveryServer server;
  const size_t colon = entry.find(':');
  server.ipv4 = entry.substr(0, colon);
  in_addr parsed{};
  if (::inet_pton(AF_INET, server.ipv4.c_str(), &parsed) != 1) throw bad("is not an IPv4 address");
  if (colon != std::string::npos) {
    const std::string port = entry.substr(colon + 1);
    char* end = nullptr;
    const long value = std::strtol(port.c_str(), &end, 10);
    if (port.empty() || *end != '\0' || value < 1 || value > 65535) throw bad("has no valid port (1-65535)");
    server.port = static_cast<uint16_t>(value);
  }
  return server;
}

}  // namespace

std::vector<DiscoveryServer> parse_discovery_servers(const std::string& text, const std::string& where) {
  std::vector<DiscoveryServer> servers;
  if (text.empty()) return servers;
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    servers.push_back(parse_one(text.substr(start, comma - start), where));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return servers;
}

std::string discovery_servers_text(const std::vector<DiscoveryServer>& servers) {
  std::string text;
  for (const auto& s : servers) text += (text.empty() ? "" : ",") + s.ipv4 + ":" + std::to_string(s.port);
  return text;
}

void use_discovery_servers(const std::vector<DiscoveryServer>& servers,
                           eprosima::fastdds::dds::DomainParticipantQos& qos) {
  bool has_udp = false;
  for (const auto& transport : qos.transport().user_transports)
    has_udp |= std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(transport) != nullptr;
  if (!has_udp && !qos.transport().use_builtin_transports)
    throw UsageError(
        "discovery servers are reached over UDP, and this participant profile has no UDPv4 transport "
        "(use --dds-profile vpf_network)");
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
  discovery.m_DiscoveryServers.clear();
  for (size_t id = 0; id < servers.size(); ++id) {
    rtps::RemoteServerAttributes server;
    rtps::Locator_t locator;
    locator.kind = LOCATOR_KIND_UDPv4;
    rtps::IPLocator::setIPv4(locator, servers[id].ipv4);
    locator.port = servers[id].port;
    server.metatrafficUnicastLocatorList.push_back(locator);
    rtps::get_server_client_default_guidPrefix(static_cast<int>(id), server.guidPrefix);
    discovery.m_DiscoveryServers.push_back(server);
  }
}

}  // namespace vpf
