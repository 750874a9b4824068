// type_description_interfaces (Jazzy): the messages of `~/get_type_description`, tied to their
// Fast DDS type supports and ROS 2 type names (as messages.hpp does for the others).
#pragma once

#include "orchard_nav/ros/messages.hpp"
#include "type_description_interfaces/srv/GetTypeDescription_RequestPubSubTypes.h"
#include "type_description_interfaces/srv/GetTypeDescription_ResponsePubSubTypes.h"

namespace orchard_nav::ros {

template <>
struct MessageTraits<type_description_interfaces::srv::GetTypeDescription_Request> {
  using PubSubType = type_description_interfaces::srv::GetTypeDescription_RequestPubSubType;
  static constexpr const char* kName = "type_description_interfaces/srv/GetTypeDescription_Request";
};

template <>
struct MessageTraits<type_description_interfaces::srv::GetTypeDescription_Response> {
  using PubSubType = type_description_interfaces::srv::GetTypeDescription_ResponsePubSubType;
  static constexpr const char* kName =
      "type_description_interfaces/srv/GetTypeDescription_Response";
};

/// type_description_interfaces/srv/GetTypeDescription.
struct GetTypeDescriptionService {
  using Request = type_description_interfaces::srv::GetTypeDescription_Request;
  using Response = type_description_interfaces::srv::GetTypeDescription_Response;
  static constexpr const char* kName = "type_description_interfaces/srv/GetTypeDescription";
};

}  // namespace orchard_nav::ros
