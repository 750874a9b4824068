// readDiscoverySettings against rcl 9.2's rules and applyDiscovery against rmw_fastrtps
// Jazzy's participant.cpp (expected values written from those sources, not from our code).
#include <gtest/gtest.h>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <map>
#include <string>

#include "orchard_nav/ros/discovery.hpp"

namespace orchard_nav::ros {
namespace {

using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::LocatorList_t;

DiscoverySettings read(const std::map<std::string, std::string>& env) {
  return readDiscoverySettings([&](const char* name) -> const char* {
    const auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  });
}

std::vector<std::string> addresses(const LocatorList_t& list) {
  std::vector<std::string> out;
  for (const auto& l : list) out.push_back(IPLocator::ip_to_string(l));
  return out;
}

eprosima::fastdds::dds::DomainParticipantQos applied(const DiscoverySettings& s) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  applyDiscovery(s, {false, 1u << 20}, qos);
  return qos;
}

std::uint32_t udpInitialPeersRange(const eprosima::fastdds::dds::DomainParticipantQos& qos) {
  for (const auto& t : qos.transport().user_transports) {
    if (auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t))
      return udp->maxInitialPeersRange;
  }
  return 0;
}

TEST(DiscoverySettingsTest, RangeDefaultsToSubnetAndUnknownValuesMeanLocalhostWithAWarning) {
  EXPECT_EQ(read({}).range, DiscoveryRange::kSubnet);
  EXPECT_EQ(read({{"ROS_AUTOMATIC_DISCOVERY_RANGE", ""}}).range, DiscoveryRange::kSubnet);
  EXPECT_EQ(read({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "OFF"}}).range, DiscoveryRange::kOff);
  EXPECT_EQ(read({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST"}}).range,
            DiscoveryRange::kLocalhost);
  EXPECT_EQ(read({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "SYSTEM_DEFAULT"}}).range,
            DiscoveryRange::kSystemDefault);
  const DiscoverySettings odd = read({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "subnet"}});
  EXPECT_EQ(odd.range, DiscoveryRange::kLocalhost);  // rcl compares case-sensitively
  ASSERT_EQ(odd.warnings.size(), 1u);
  EXPECT_NE(odd.warnings[0].find("assuming localhost only"), std::string::npos);
  EXPECT_TRUE(read({}).warnings.empty());
}

TEST(DiscoverySettingsTest, StaticPeersSplitOnSemicolonsAndAreIgnoredWithOff) {
  EXPECT_EQ(read({{"ROS_STATIC_PEERS", "10.0.0.2;;robot.local;"}}).static_peers,
            (std::vector<std::string>{"10.0.0.2", "robot.local"}));
  const DiscoverySettings off =
      read({{"ROS_AUTOMATIC_DISCOVERY_RANGE", "OFF"}, {"ROS_STATIC_PEERS", "10.0.0.2"}});
  EXPECT_TRUE(off.static_peers.empty());
  ASSERT_EQ(off.warnings.size(), 1u);
  EXPECT_NE(off.warnings[0].find("ROS_STATIC_PEERS will be ignored"), std::string::npos);
  const DiscoverySettings long_peer = read({{"ROS_STATIC_PEERS", std::string(256, 'a')}});
  EXPECT_TRUE(long_peer.static_peers.empty());
  EXPECT_EQ(long_peer.warnings.size(), 1u);
}

TEST(DiscoverySettingsTest, LocalhostOnlyOneWinsOverRangeAndPeersZeroDoesNot) {
  const DiscoverySettings on = read({{"ROS_LOCALHOST_ONLY", "1"},
                                     {"ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET"},
                                     {"ROS_STATIC_PEERS", "10.0.0.2"}});
  EXPECT_EQ(on.range, DiscoveryRange::kLocalhost);
  EXPECT_TRUE(on.static_peers.empty());
  EXPECT_EQ(on.warnings.size(), 2u);  // deprecated, and range/peers ignored
  const DiscoverySettings off = read({{"ROS_LOCALHOST_ONLY", "0"}, {"ROS_STATIC_PEERS", "h"}});
  EXPECT_EQ(off.range, DiscoveryRange::kSubnet);
  EXPECT_EQ(off.static_peers, std::vector<std::string>{"h"});
  EXPECT_EQ(off.warnings.size(), 1u);  // deprecated only
}

TEST(DiscoverySettingsTest, SuperClientOnlyWithADiscoveryServer) {
  EXPECT_FALSE(read({{"ROS_SUPER_CLIENT", "TRUE"}}).super_client);
  EXPECT_TRUE(read({{"ROS_SUPER_CLIENT", "True"}, {"ROS_DISCOVERY_SERVER", "127.0.0.1:11811"}})
                  .super_client);
  const DiscoverySettings bad =
      read({{"ROS_SUPER_CLIENT", "yes"}, {"ROS_DISCOVERY_SERVER", "127.0.0.1:11811"}});
  EXPECT_FALSE(bad.super_client);
  EXPECT_EQ(bad.warnings.size(), 1u);
}

TEST(DiscoverySettingsTest, EnvironmentForAChildReadsBackAsTheSameSettings) {
  DiscoverySettings s;
  s.range = DiscoveryRange::kLocalhost;
  s.static_peers = {"10.0.0.2", "10.0.0.3"};
  s.discovery_server = "127.0.0.1:11811";
  s.super_client = true;
  std::map<std::string, std::string> env = {{"ROS_LOCALHOST_ONLY", "1"}};  // a shell's, replaced
  for (const std::string& entry : discoveryEnvironment(s)) {
    env[entry.substr(0, entry.find('='))] = entry.substr(entry.find('=') + 1);
  }
  const DiscoverySettings back = read(env);
  EXPECT_EQ(back.range, s.range);
  EXPECT_EQ(back.static_peers, s.static_peers);
  EXPECT_EQ(back.discovery_server, s.discovery_server);
  EXPECT_TRUE(back.super_client);
  EXPECT_TRUE(back.warnings.empty());
}

TEST(DiscoveryQosTest, SubnetKeepsFastDdsDefaultsAndAddsMulticastAfterStaticPeers) {
  const auto plain = applied({});
  EXPECT_TRUE(plain.wire_protocol().builtin.initialPeersList.empty());
  EXPECT_TRUE(plain.wire_protocol().builtin.metatrafficMulticastLocatorList.empty());
  EXPECT_TRUE(plain.wire_protocol().builtin.metatrafficUnicastLocatorList.empty());
  EXPECT_FALSE(plain.transport().use_builtin_transports);
  DiscoverySettings peers;
  peers.static_peers = {"10.1.2.3"};
  const auto q = applied(peers);
  EXPECT_EQ(addresses(q.wire_protocol().builtin.initialPeersList),
            (std::vector<std::string>{"10.1.2.3", "239.255.0.1"}));
  EXPECT_EQ(udpInitialPeersRange(q), 4u);  // Fast DDS' default
}

TEST(DiscoveryQosTest, LocalhostHasNoMulticastAndAnnouncesToPeersAndLoopback) {
  DiscoverySettings s;
  s.range = DiscoveryRange::kLocalhost;
  s.static_peers = {"10.1.2.3"};
  const auto q = applied(s);
  const auto& builtin = q.wire_protocol().builtin;
  EXPECT_TRUE(builtin.metatrafficMulticastLocatorList.empty());
  EXPECT_EQ(builtin.metatrafficUnicastLocatorList.size(), 1u);
  EXPECT_EQ(addresses(builtin.initialPeersList),
            (std::vector<std::string>{"10.1.2.3", "127.0.0.1"}));
  EXPECT_EQ(udpInitialPeersRange(q), 32u);
}

TEST(DiscoveryQosTest, OffAllowsOnlyItselfAndNoPeers) {
  DiscoverySettings s;
  s.range = DiscoveryRange::kOff;
  s.static_peers = {"10.1.2.3"};  // even if given directly
  const auto q = applied(s);
  EXPECT_EQ(q.allocation().participants.maximum, 1u);
  EXPECT_TRUE(q.wire_protocol().builtin.initialPeersList.empty());
  EXPECT_EQ(q.wire_protocol().builtin.metatrafficUnicastLocatorList.size(), 1u);
}

TEST(DiscoveryQosTest, SuperClientUsesTheServersAndBadInputIsRefused) {
  DiscoverySettings s;
  s.discovery_server = "127.0.0.1:11811";
  s.super_client = true;
  const auto q = applied(s);
  EXPECT_EQ(q.wire_protocol().builtin.discovery_config.discoveryProtocol,
            eprosima::fastrtps::rtps::DiscoveryProtocol_t::SUPER_CLIENT);
  EXPECT_EQ(q.wire_protocol().builtin.discovery_config.m_DiscoveryServers.size(), 1u);
  DiscoverySettings unresolvable;
  unresolvable.static_peers = {"no-such-host.invalid"};
  EXPECT_THROW(applied(unresolvable), std::invalid_argument);
}

}  // namespace
}  // namespace orchard_nav::ros
