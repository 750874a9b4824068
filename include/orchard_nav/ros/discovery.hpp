// Discovery settings as a Jazzy process reads them from its environment (rcl 9.2's init.c,
// discovery_options.c and localhost.c) and as rmw_fastrtps Jazzy applies them to the
// participant (rmw_fastrtps_shared_cpp/src/participant.cpp), on Debian's Fast DDS 2.9.1.
//
//   ROS_AUTOMATIC_DISCOVERY_RANGE  "" / SUBNET (default), LOCALHOST, OFF, SYSTEM_DEFAULT; any
//                                  other value: LOCALHOST with a warning (as rcl)
//   ROS_STATIC_PEERS               ';'-separated hosts or IPv4 addresses, unicast initial peers
//                                  (ignored with OFF, as rcl)
//   ROS_LOCALHOST_ONLY             deprecated: a value starting with '1' forces LOCALHOST and
//                                  drops the static peers (as rcl, with its warning)
//   ROS_DISCOVERY_SERVER           Fast DDS itself makes a SIMPLE participant a client of these
//                                  servers
//                                  (RTPSDomainImpl::clientServerEnvironmentCreationOverride,
//                                  in 2.9.1 as in Jazzy's 2.14)
//   ROS_SUPER_CLIENT               TRUE/true/True/1 with ROS_DISCOVERY_SERVER: a super client.
//                                  Fast DDS 2.14 reads it; 2.9.1 does not, so we apply it here.
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <cstdint>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace orchard_nav::ros {

/// rmw_automatic_discovery_range_t without NOT_SET (rcl always resolves it).
enum class DiscoveryRange { kOff, kLocalhost, kSubnet, kSystemDefault };

/// The name rcl's ROS_AUTOMATIC_DISCOVERY_RANGE uses for a range ("OFF", "LOCALHOST", ...).
const char* toString(DiscoveryRange range);

struct DiscoverySettings {
  DiscoveryRange range = DiscoveryRange::kSubnet;
  /// Hosts or IPv4 addresses (at most 255 characters each, as rmw's static peer buffer).
  std::vector<std::string> static_peers;
  /// `ROS_DISCOVERY_SERVER` as exported (empty: none); Fast DDS parses it.
  std::string discovery_server;
  /// `ROS_SUPER_CLIENT` is true and a discovery server is set.
  bool super_client = false;
  /// What rcl (or Fast DDS, for ROS_SUPER_CLIENT) would warn about while reading these.
  std::vector<std::string> warnings;
};

/// Reads the settings as rcl 9.2 resolves them. `getenv` is injectable for tests.
DiscoverySettings readDiscoverySettings(const std::function<const char*(const char*)>& getenv =
                                            [](const char* n) { return std::getenv(n); });

/// The "NAME=value" entries that make a child process read exactly `settings` whatever its
/// parent's environment holds (every discovery variable is set, empty when unused).
std::vector<std::string> discoveryEnvironment(const DiscoverySettings& settings);

/// Transports and discovery of our participant.
struct ParticipantTransport {
  bool shared_memory = false;             ///< SHM next to UDPv4 (ContextOptions::shared_memory)
  std::uint32_t socket_buffer_bytes = 0;  ///< UDP send and receive buffers; 0: Fast DDS default
};

/// Sets the participant's transports (UDPv4, plus SHM when asked) and its discovery as
/// rmw_fastrtps Jazzy does for `settings.range`:
///  - OFF: at most 1 participant (itself), no multicast listening locator (a default unicast
///    one instead), no initial peers: only entities of this participant match;
///  - LOCALHOST: no multicast listening locator, UDPv4 with maxInitialPeersRange 32, initial
///    peers = the static peers and 127.0.0.1 (announcements go to the ports of participants
///    0..31 of those hosts, never to the multicast group);
///  - SUBNET: Fast DDS' default multicast discovery; with static peers, initial peers = those
///    and 239.255.0.1 (so multicast announcements go on);
///  - SYSTEM_DEFAULT: Fast DDS' default (static peers ignored, as rmw_fastrtps);
///  - super_client: SUPER_CLIENT of the ROS_DISCOVERY_SERVER servers.
/// @throws std::invalid_argument when a static peer does not resolve to an IPv4 address
/// (rmw_fastrtps then fails the participant too) or ROS_DISCOVERY_SERVER does not parse.
void applyDiscovery(const DiscoverySettings& settings, const ParticipantTransport& transport,
                    eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace orchard_nav::ros
