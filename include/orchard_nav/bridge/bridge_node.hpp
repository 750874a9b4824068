// The bridge node (executable orchard_nav_bridge): a Foxglove WebSocket server on the ROS
// graph. It relays the configured topics to clients as CDR bytes (a DDS reader per topic,
// created when the first client subscribes and deleted when the last one leaves), publishes
// what clients send on the configured client-publish topics (latched writers created at
// start), calls std_srvs/Trigger services for them, and serves the mission page over HTTP on
// the same port. Parameters: params/bridge.yaml; usage: docs/bridge.md.
#pragma once

#include <cstdint>
#include <memory>

#include "orchard_nav/ros/node.hpp"

namespace orchard_nav::bridge {

class BridgeNode {
 public:
  /// Declares and checks the parameters, creates the DDS endpoints and starts listening.
  /// @throws ros::ParameterError for bad parameters (including an unusable address), and
  /// std::runtime_error if the port cannot be bound.
  BridgeNode(ros::Context& context, ros::NodeOptions options);
  ~BridgeNode();
  BridgeNode(const BridgeNode&) = delete;
  BridgeNode& operator=(const BridgeNode&) = delete;

  /// The TCP port the server listens on (the `port` parameter, or the one chosen for 0).
  std::uint16_t port() const;
  /// Closes client connections and stops the network thread (before entities are deleted).
  void onShutdown();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orchard_nav::bridge
