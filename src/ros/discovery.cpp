#include "orchard_nav/ros/discovery.hpp"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <memory>
#include <stdexcept>

namespace orchard_nav::ros {

namespace {

using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

// rmw's RMW_DISCOVERY_OPTIONS_STATIC_PEERS_MAX_LENGTH, with its terminating NUL.
constexpr std::size_t kStaticPeerMaxLength = 256;
// rmw_fastrtps Jazzy's UDP maxInitialPeersRange for LOCALHOST: participants per host reached.
constexpr std::uint32_t kLocalhostInitialPeersRange = 32;

std::string value(const std::function<const char*(const char*)>& getenv, const char* name) {
  const char* v = getenv(name);
  return v == nullptr ? std::string() : std::string(v);
}

DiscoveryRange parseRange(const std::string& text, std::vector<std::string>& warnings) {
  if (text.empty() || text == "SUBNET") return DiscoveryRange::kSubnet;
  if (text == "OFF") return DiscoveryRange::kOff;
  if (text == "LOCALHOST") return DiscoveryRange::kLocalhost;
  if (text == "SYSTEM_DEFAULT") return DiscoveryRange::kSystemDefault;
  warnings.push_back("Invalid value '" + text +
                     "' specified for 'ROS_AUTOMATIC_DISCOVERY_RANGE', assuming localhost only");
  return DiscoveryRange::kLocalhost;
}

// rcutils_split(';'): empty tokens are dropped.
std::vector<std::string> parsePeers(const std::string& text, std::vector<std::string>& warnings) {
  std::vector<std::string> peers;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(';', start), text.size());
    const std::string peer = text.substr(start, end - start);
    if (peer.size() > kStaticPeerMaxLength - 1) {
      warnings.push_back("Static peer " + peer +
                         " specified to 'ROS_STATIC_PEERS' is too long (maximum of 255); skipping");
    } else if (!peer.empty()) {
      peers.push_back(peer);
    }
    start = end + 1;
  }
  return peers;
}

// Fast DDS 2.14's ros_super_client_env().
bool parseSuperClient(const std::string& text, std::vector<std::string>& warnings) {
  if (text == "TRUE" || text == "true" || text == "True" || text == "1") return true;
  if (!text.empty() && text != "FALSE" && text != "false" && text != "False" && text != "0") {
    warnings.push_back("Invalid value for ROS_SUPER_CLIENT environment variable : " + text);
  }
  return false;
}

Locator_t ipv4Locator(const std::string& host) {
  const auto resolved = IPLocator::resolveNameDNS(host);
  if (resolved.first.empty()) {
    throw std::invalid_argument("ROS_STATIC_PEERS: unable to resolve peer " + host +
                                " to an IPv4 address");
  }
  Locator_t locator;
  IPLocator::setIPv4(locator, *resolved.first.begin());
  return locator;
}

}  // namespace

const char* toString(DiscoveryRange range) {
  switch (range) {
    case DiscoveryRange::kOff:
      return "OFF";
    case DiscoveryRange::kLocalhost:
      return "LOCALHOST";
    case DiscoveryRange::kSubnet:
      return "SUBNET";
    case DiscoveryRange::kSystemDefault:
      return "SYSTEM_DEFAULT";
  }
  return "SUBNET";
}

DiscoverySettings readDiscoverySettings(const std::function<const char*(const char*)>& getenv) {
  DiscoverySettings s;
  const std::string localhost_only = value(getenv, "ROS_LOCALHOST_ONLY");
  if (!localhost_only.empty()) {
    s.warnings.push_back(
        "ROS_LOCALHOST_ONLY is deprecated but still honored if it is enabled. Use "
        "ROS_AUTOMATIC_DISCOVERY_RANGE and ROS_STATIC_PEERS instead.");
  }
  if (!localhost_only.empty() && localhost_only[0] == '1') {
    s.warnings.push_back(
        "'localhost_only' is enabled, 'automatic_discovery_range' and 'static_peers' will be "
        "ignored.");
    s.range = DiscoveryRange::kLocalhost;
  } else {
    s.range = parseRange(value(getenv, "ROS_AUTOMATIC_DISCOVERY_RANGE"), s.warnings);
    const std::vector<std::string> peers =
        parsePeers(value(getenv, "ROS_STATIC_PEERS"), s.warnings);
    if (s.range == DiscoveryRange::kOff) {
      if (!peers.empty()) {
        s.warnings.push_back(
            "Note: ROS_AUTOMATIC_DISCOVERY_RANGE is set to OFF, but found static peers in "
            "ROS_STATIC_PEERS. ROS_STATIC_PEERS will be ignored.");
      }
    } else {
      s.static_peers = peers;
    }
  }
  s.discovery_server = value(getenv, "ROS_DISCOVERY_SERVER");
  const bool super_client = parseSuperClient(value(getenv, "ROS_SUPER_CLIENT"), s.warnings);
  s.super_client = super_client && !s.discovery_server.empty();
  return s;
}

std::vector<std::string> discoveryEnvironment(const DiscoverySettings& settings) {
  std::string peers;
  for (const std::string& p : settings.static_peers) peers += (peers.empty() ? "" : ";") + p;
  return {"ROS_LOCALHOST_ONLY=",
          std::string("ROS_AUTOMATIC_DISCOVERY_RANGE=") + toString(settings.range),
          "ROS_STATIC_PEERS=" + peers, "ROS_DISCOVERY_SERVER=" + settings.discovery_server,
          std::string("ROS_SUPER_CLIENT=") + (settings.super_client ? "TRUE" : "")};
}

void applyDiscovery(const DiscoverySettings& settings, const ParticipantTransport& transport,
                    eprosima::fastdds::dds::DomainParticipantQos& qos) {
  auto& builtin = qos.wire_protocol().builtin;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  if (transport.socket_buffer_bytes > 0) {
    udp->sendBufferSize = transport.socket_buffer_bytes;
    udp->receiveBufferSize = transport.socket_buffer_bytes;
  }
  switch (settings.range) {
    case DiscoveryRange::kOff:
      qos.allocation().participants.initial = 1;
      qos.allocation().participants.maximum = 1;
      qos.allocation().participants.increment = 0;
      builtin.metatrafficMulticastLocatorList.clear();
      // A default unicast locator keeps Fast DDS from adding its default multicast one.
      builtin.metatrafficUnicastLocatorList.push_back(Locator_t());
      break;
    case DiscoveryRange::kLocalhost:
      builtin.metatrafficMulticastLocatorList.clear();
      builtin.metatrafficUnicastLocatorList.push_back(Locator_t());
      udp->maxInitialPeersRange = kLocalhostInitialPeersRange;
      break;
    case DiscoveryRange::kSubnet:
    case DiscoveryRange::kSystemDefault:
      break;
  }
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.push_back(udp);
  if (transport.shared_memory) {
    qos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  }

  if (settings.range == DiscoveryRange::kLocalhost || settings.range == DiscoveryRange::kSubnet) {
    // No port: Fast DDS tries the ports of participants 0..maxInitialPeersRange-1 (RTPS 9.6.1.1).
    for (const std::string& peer : settings.static_peers) {
      builtin.initialPeersList.push_back(ipv4Locator(peer));
    }
  }
  if (settings.range == DiscoveryRange::kLocalhost) {
    Locator_t localhost;
    IPLocator::setIPv4(localhost, 127, 0, 0, 1);
    builtin.initialPeersList.push_back(localhost);
  }
  if (settings.range == DiscoveryRange::kSubnet && !builtin.initialPeersList.empty()) {
    // Initial peers replace the multicast announcement; rmw_fastrtps adds the group back.
    Locator_t multicast;
    IPLocator::setIPv4(multicast, 239, 255, 0, 1);
    builtin.initialPeersList.push_back(multicast);
  }

  if (settings.super_client) {
    auto& discovery = builtin.discovery_config;
    discovery.m_DiscoveryServers.clear();
    if (!eprosima::fastdds::rtps::load_environment_server_info(settings.discovery_server,
                                                               discovery.m_DiscoveryServers) ||
        discovery.m_DiscoveryServers.empty()) {
      throw std::invalid_argument("ROS_DISCOVERY_SERVER='" + settings.discovery_server +
                                  "': not a ';'-separated list of server addresses");
    }
    discovery.discoveryProtocol = eprosima::fastrtps::rtps::DiscoveryProtocol_t::SUPER_CLIENT;
  }
}

}  // namespace orchard_nav::ros
