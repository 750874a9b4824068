// Records DDS topics to an MCAP file in the ROS 2 profile, as `ros2 bag record -s mcap` does:
// one `ros2msg` schema per type carrying the concatenated .msg definitions, one `cdr` channel
// per topic, and each message's CDR bytes with their 4-byte encapsulation header. Log and
// publish times are the node's clock (sim time in a scenario run).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "orchard_nav/mcap/mcap_writer.hpp"
#include "orchard_nav/msgs/type_registry.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav::runner {

class TopicRecorder {
 public:
  /// @throws std::runtime_error naming the path when the file cannot be written.
  TopicRecorder(ros::Node& node, const std::string& mcap_path) : node_(node), writer_(mcap_path) {}

  /// Subscribes `topic` with `qos` (best effort matches every publisher; use reliable
  /// transient local for latched topics so the last sample is recorded too) and writes every
  /// `keep_every`-th message received (the first one included).
  /// @pre keep_every >= 1 (throws std::invalid_argument).
  template <typename Message>
  void record(const std::string& topic, const ros::Qos& qos, std::uint32_t keep_every = 1) {
    if (keep_every < 1) throw std::invalid_argument("TopicRecorder: keep_every must be >= 1");
    const std::string type = ros::MessageTraits<Message>::kName;
    auto schema = schemas_.find(type);
    if (schema == schemas_.end()) {
      schema = schemas_
                   .emplace(type, writer_.addSchema(type, mcap::kRos2SchemaEncoding,
                                                    msgs::builtinTypes().ros2msgDefinition(type)))
                   .first;
    }
    const std::uint16_t channel =
        writer_.addChannel(node_.resolve(topic), schema->second, mcap::kCdrMessageEncoding,
                           {{mcap::kOfferedQosProfilesKey, ""}});
    auto sequence = std::make_shared<std::uint32_t>(0);
    auto received = std::make_shared<std::uint64_t>(0);
    subscriptions_.push_back(node_.createSubscription<Message>(
        topic, qos,
        [this, channel, sequence, received, keep_every](const std::shared_ptr<const Message>& msg) {
          if ((*received)++ % keep_every != 0) return;
          typename ros::MessageTraits<Message>::PubSubType type_support;
          auto* sample = const_cast<Message*>(msg.get());
          eprosima::fastrtps::rtps::SerializedPayload_t payload(
              type_support.getSerializedSizeProvider(sample)());
          if (!type_support.serialize(sample, &payload)) return;
          const auto now = static_cast<std::uint64_t>(node_.clock().nowNs());
          writer_.write(channel, (*sequence)++, now, now, payload.data, payload.length);
        }));
  }

  std::uint64_t messageCount() const { return writer_.messageCount(); }
  /// Stops recording and writes the summary. Idempotent.
  void close() {
    subscriptions_.clear();
    writer_.close();
  }

 private:
  ros::Node& node_;
  mcap::McapWriter writer_;
  std::map<std::string, std::uint16_t> schemas_;
  std::vector<std::shared_ptr<void>> subscriptions_;
};

}  // namespace orchard_nav::runner
