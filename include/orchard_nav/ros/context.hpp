// The process-wide DDS side of the ROS-style layer: one DomainParticipant shared by every
// node of the process (as rmw does per rclcpp context), its Publisher/Subscriber, topics, the
// executor, and the `ros_discovery_info` publication that lets `ros2 node list` see our nodes.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "orchard_nav/ros/discovery.hpp"
#include "orchard_nav/ros/executor.hpp"
#include "orchard_nav/ros/qos.hpp"

namespace orchard_nav::ros {

using Gid = std::array<std::uint8_t, 16>;  ///< GUID prefix + entity id, as rmw_fastrtps forms it
Gid toGid(const eprosima::fastrtps::rtps::GUID_t& guid);

struct ContextOptions {
  /// DDS domain; negative: `ROS_DOMAIN_ID` from the environment, else 0.
  int domain_id = -1;
  /// Shared memory next to UDPv4. Off by default: Debian's Fast DDS 2.9.1 SHM segments do not
  /// match Jazzy's 2.14, so a mixed host would silently lose data. `ORCHARD_NAV_SHM=1` turns
  /// it on for hosts where every participant is ours.
  bool shared_memory = false;
  /// UDP socket buffer sizes in bytes (a 64×2048 cloud is ~6 MB); the kernel caps them at
  /// net.core.rmem_max / wmem_max.
  std::uint32_t socket_buffer_bytes = 8u * 1024u * 1024u;
  /// The `--ros-args --enclave` value (empty: "/"), announced in the participant's USER_DATA
  /// and, with `ROS_SECURITY_ENABLE=true`, the keystore enclave whose credentials the
  /// participant uses (security.hpp; `ROS_SECURITY_ENCLAVE_OVERRIDE` takes precedence there).
  std::string enclave = {};
  /// Discovery range, static peers and discovery server (discovery.hpp); nullopt: read from
  /// the environment as rcl reads it (ROS_AUTOMATIC_DISCOVERY_RANGE, ROS_STATIC_PEERS,
  /// ROS_LOCALHOST_ONLY, ROS_DISCOVERY_SERVER, ROS_SUPER_CLIENT).
  std::optional<DiscoverySettings> discovery = std::nullopt;
};

/// Resolves the domain from ContextOptions and `ROS_DOMAIN_ID`.
/// @throws std::invalid_argument for a ROS_DOMAIN_ID that is not an integer in [0, 232].
int resolveDomainId(int requested);

class Context;

/// While it lives, binds `executor` on the constructing thread as `context.executor()`: the
/// entities a node creates under it are served by that executor, so a process can give each
/// node an executor and thread of its own (orchard_nav_container --isolated, as rclcpp's
/// component_container_isolated does). The thread that spins `executor` holds a scope too,
/// so entities a callback creates later land on it as well. Scopes nest.
class ExecutorScope {
 public:
  ExecutorScope(const Context& context, Executor& executor);
  ~ExecutorScope();
  ExecutorScope(const ExecutorScope&) = delete;
  ExecutorScope& operator=(const ExecutorScope&) = delete;

 private:
  const Context* previous_context_;
  Executor* previous_executor_;
};

class Context {
 public:
  explicit Context(ContextOptions options = {});
  /// Deletes every DDS entity, in reverse order of creation.
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  int domainId() const { return domain_id_; }
  bool sharedMemory() const { return options_.shared_memory; }
  /// Whether the participant runs with DDS-Security (creates it if needed).
  bool secured();
  /// The executor that entities created now, on this thread, register with: the one an
  /// ExecutorScope has bound on this thread for this context, else the context's own. Each
  /// endpoint, timer and node keeps the executor it got at its creation.
  Executor& executor();

  /// The participant, created on first use so that a node whose parameters are bad fails
  /// before anything reaches the wire; secured as SROS2 secures it when the environment asks.
  /// @throws SecurityError in Enforce mode without credentials, std::runtime_error if Fast DDS
  /// refuses (e.g. credentials that do not verify).
  eprosima::fastdds::dds::DomainParticipant& participant();
  eprosima::fastdds::dds::Publisher& publisher();
  eprosima::fastdds::dds::Subscriber& subscriber();
  /// Finds or creates the topic, registering the type the first time it is used.
  eprosima::fastdds::dds::Topic& topic(const std::string& dds_topic,
                                       eprosima::fastdds::dds::TypeSupport type);

  /// The ROS graph of this process for ros_discovery_info.
  void addNode(const std::string& ns, const std::string& name);
  void removeNode(const std::string& ns, const std::string& name);
  void addEndpoint(const std::string& ns, const std::string& name, const Gid& gid, bool is_writer);
  void removeEndpoint(const std::string& ns, const std::string& name, const Gid& gid);
  /// The participant's GID and every node with its endpoints, as last published.
  struct NodeEntities {
    std::string ns, name;
    std::vector<Gid> readers, writers;
  };
  std::vector<NodeEntities> graph() const;

  /// The remote participants (any vendor) discovery has found and not yet lost, by GUID
  /// prefix, as rmw_fastrtps' participant listener records them for its graph cache. Fast DDS
  /// 2.9.1 does not implement DomainParticipant::get_discovered_participants.
  std::vector<Gid> discoveredParticipants() const;

 private:
  // Installed at creation (as rmw_fastrtps does, with an empty status mask) so that no
  // discovery event is missed.
  class ParticipantTracker : public eprosima::fastdds::dds::DomainParticipantListener {
   public:
    void on_participant_discovery(
        eprosima::fastdds::dds::DomainParticipant* participant,
        eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
    std::vector<Gid> participants() const;

   private:
    mutable std::mutex mutex_;
    std::vector<Gid> participants_;
  };

  void publishGraph();
  void createParticipant();
  void createDiscoveryWriter();

  ContextOptions options_;
  int domain_id_;
  ParticipantTracker tracker_;  // outlives the participant
  Executor executor_;
  mutable std::mutex mutex_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::vector<eprosima::fastdds::dds::Topic*> topics_;  // in creation order
  eprosima::fastdds::dds::DataWriter* discovery_writer_ = nullptr;
  eprosima::fastdds::dds::DataReader* discovery_reader_ = nullptr;  // never read (see .cpp)
  bool secured_ = false;
  std::vector<NodeEntities> nodes_;
};

/// The Fast DDS endpoint QoS our layer uses for a ROS QoS, with `typehash=…;` USER_DATA.
void applyQos(const Qos& qos, const std::string& type_hash, bool shared_memory,
              eprosima::fastdds::dds::DataWriterQos& out);
void applyQos(const Qos& qos, const std::string& type_hash, bool shared_memory,
              eprosima::fastdds::dds::DataReaderQos& out);

}  // namespace orchard_nav::ros
