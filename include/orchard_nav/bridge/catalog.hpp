// What the bridge offers: the topics it relays to clients, the topics clients may publish and
// the services they may call, with ids, QoS and ros2msg schemas. Built once from the node's
// parameters and the message registry; read-only afterwards (shared by every session).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "orchard_nav/bridge/protocol.hpp"
#include "orchard_nav/msgs/type_registry.hpp"

namespace orchard_nav::bridge {

/// The complete `ros2msg` definition of a message as rosbag2 and ros-foxglove-bridge write it:
/// the type's .msg text, then for each referenced type a line of 80 '=', `MSG: pkg/Name` and its
/// text (TypeRegistry::ros2msgDefinition(), the text the MCAP recordings carry too). Dependencies
/// are named `pkg/Name` (no `/msg/`), as they are written in .msg fields, because
/// @foxglove/rosmsg (the Foxglove app's parser) resolves a field type `std_msgs/Header` only
/// against `MSG: std_msgs/Header`.
/// @throws std::out_of_range for an unknown type.
std::string foxgloveRos2msgSchema(const msgs::TypeRegistry& types, const std::string& type_name);

/// The DDS QoS a relayed or published topic uses (docs/design.md section 2).
enum class TopicQos {
  kBestEffort,  ///< best effort, volatile, keep last 5: reads reliable and best-effort writers
  kReliable,    ///< reliable, volatile, keep last 10
  kLatched,     ///< reliable, transient local, keep last 1 (/waypoints, /plan)
};
/// "best_effort", "reliable", "latched". @throws std::invalid_argument for anything else.
TopicQos topicQosFromString(const std::string& name);
std::string toString(TopicQos qos);

/// The bridge's configuration, as the node's parameters give it (params/bridge.yaml).
struct BridgeParameters {
  /// Relayed topics (ROS names); topic_types[i] is the ROS type of topics[i] (`pkg/msg/Name`,
  /// one of msgs::builtinTypes()), topic_qos[i] its QoS name. Same lengths, no duplicates.
  std::vector<std::string> topics;
  std::vector<std::string> topic_types;
  std::vector<std::string> topic_qos;
  /// Topics clients may publish through clientPublish, with their types (same length); their
  /// writers are latched (reliable, transient local, depth 1) as docs/design.md gives /waypoints.
  std::vector<std::string> client_publish_topics;
  std::vector<std::string> client_publish_types;
  /// std_srvs/srv/Trigger services clients may call (ROS names).
  std::vector<std::string> trigger_services;
  /// Largest client message handled [bytes], 1 KiB … 256 MiB; bigger ones get an error status.
  std::size_t max_message_bytes = 4u * 1024u * 1024u;

  /// @throws std::invalid_argument naming the field and what was expected.
  void validate(const msgs::TypeRegistry& types) const;
};

/// A relayed topic: its channel and QoS.
struct RelayedTopic {
  ChannelInfo channel;
  TopicQos qos = TopicQos::kBestEffort;
};
/// A topic clients may publish.
struct PublishableTopic {
  std::string topic;
  std::string type;
};

class Catalog {
 public:
  /// Channel ids are 1…N and service ids 1…M, in parameter order.
  /// @pre `types` outlives the catalog.
  /// @throws std::invalid_argument as BridgeParameters::validate().
  Catalog(const BridgeParameters& parameters, const msgs::TypeRegistry& types);

  /// The message definitions the catalog was built from.
  const msgs::TypeRegistry& types() const { return *types_; }

  const std::vector<RelayedTopic>& topics() const { return topics_; }
  const std::vector<PublishableTopic>& publishable() const { return publishable_; }
  const std::vector<ServiceInfo>& services() const { return services_; }
  std::size_t maxMessageBytes() const { return max_message_bytes_; }
  std::vector<ChannelInfo> channels() const;

  /// The relayed topic with this channel id, or nullptr.
  const RelayedTopic* topicByChannel(std::uint32_t channel_id) const;
  /// Index into publishable() of a topic name, if clients may publish it.
  std::optional<std::size_t> publishableIndex(const std::string& topic) const;
  /// Index into services() of a service id, if it exists.
  std::optional<std::size_t> serviceIndex(std::uint32_t service_id) const;

 private:
  std::vector<RelayedTopic> topics_;
  std::vector<PublishableTopic> publishable_;
  std::vector<ServiceInfo> services_;
  std::size_t max_message_bytes_;
  const msgs::TypeRegistry* types_;
};

}  // namespace orchard_nav::bridge
