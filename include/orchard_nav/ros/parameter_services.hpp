// The parameter interface every rclcpp node offers, on a node's ParameterStore:
// ~/get_parameters, ~/get_parameter_types, ~/list_parameters, ~/describe_parameters,
// ~/set_parameters, ~/set_parameters_atomically (rcl_interfaces/srv/*, rclcpp's parameter QoS)
// and /parameter_events (new_parameters once at start-up, changed_parameters on every accepted
// change, with the node's fully qualified name).
//
// Every request runs on the executor's thread, like every subscription and timer callback, so
// an accepted change is applied between two control or planning cycles, never inside one.
#pragma once

#include <memory>

#include "orchard_nav/ros/parameters.hpp"

namespace orchard_nav::ros {

class Node;

class ParameterServices {
 public:
  /// Creates the six services and the /parameter_events publisher, and publishes the
  /// start-up event. @pre node.finishParameters() has run (the node is on the graph).
  ParameterServices(Node& node, ParameterStore& store);
  ~ParameterServices();
  ParameterServices(const ParameterServices&) = delete;
  ParameterServices& operator=(const ParameterServices&) = delete;

 private:
  struct Endpoints;
  std::unique_ptr<Endpoints> endpoints_;
};

}  // namespace orchard_nav::ros
