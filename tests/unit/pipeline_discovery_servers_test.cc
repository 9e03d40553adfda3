// Discovery servers as users give them (--discovery-servers, VPF_DISCOVERY_SERVERS): the
// list's order is each server's id, the port is optional, and a bad entry is one clear
// error naming where it came from and which entry. A client needs a UDP transport.
#include <gtest/gtest.h>

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "pipeline/discovery_servers.h"
#include "pipeline/errors.h"

namespace vpf {
namespace {

namespace rtps = eprosima::fastrtps::rtps;

TEST(DiscoveryServers, ParsesAddressesWithAndWithoutPorts) {
  const auto servers = parse_discovery_servers("10.0.0.5:11900,192.168.1.2", "--discovery-servers");
  ASSERT_EQ(servers.size(), 2u);
  EXPECT_EQ(servers[0].ipv4, "10.0.0.5");
  EXPECT_EQ(servers[0].port, 11900);
  EXPECT_EQ(servers[1].ipv4, "192.168.1.2");
  EXPECT_EQ(servers[1].port, 11811);
  EXPECT_EQ(discovery_servers_text(servers), "10.0.0.5:11900,192.168.1.2:11811");
  EXPECT_TRUE(parse_discovery_servers("", "x").empty());
}

TEST(DiscoveryServers, BadEntriesNameWhereAndWhich) {
  for (const char* bad :
       {"robot-pc:11811", "10.0.0.5:0", "10.0.0.5:70000", "10.0.0.5:", "10.0.0.5,,10.0.0.6", "1.2.3"}) {
    try {
      parse_discovery_servers(bad, "VPF_DISCOVERY_SERVERS");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("VPF_DISCOVERY_SERVERS: discovery server '"), std::string::npos) << e.what();
    }
  }
}

TEST(DiscoveryServers, MakeTheParticipantAClientOfEachInListOrder) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  use_discovery_servers(parse_discovery_servers("10.0.0.5,10.0.0.6:12000", "test"), qos);
  const auto& discovery = qos.wire_protocol().builtin.discovery_config;
  EXPECT_EQ(discovery.discoveryProtocol, rtps::DiscoveryProtocol_t::CLIENT);
  ASSERT_EQ(discovery.m_DiscoveryServers.size(), 2u);
  auto server = discovery.m_DiscoveryServers.begin();
  for (int id = 0; id < 2; ++id, ++server) {
    rtps::GuidPrefix_t expected;
    rtps::get_server_client_default_guidPrefix(id, expected);
    EXPECT_EQ(server->guidPrefix, expected) << "server " << id;
    ASSERT_EQ(server->metatrafficUnicastLocatorList.size(), 1u);
  }
  EXPECT_EQ(discovery.m_DiscoveryServers.back().metatrafficUnicastLocatorList.begin()->port, 12000u);
}

TEST(DiscoveryServers, ASharedMemoryOnlyProfileIsRefused) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  EXPECT_THROW(use_discovery_servers(parse_discovery_servers("10.0.0.5", "test"), qos), UsageError);
}

}  // namespace
}  // namespace vpf
