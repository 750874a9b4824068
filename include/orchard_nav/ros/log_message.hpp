// rcl_interfaces/msg/Log for the typed endpoints (Publisher, Subscription) of the /rosout topic.
#pragma once

#include "orchard_nav/ros/messages.hpp"
#include "rcl_interfaces/msg/LogPubSubTypes.h"

namespace orchard_nav::ros {

template <>
struct MessageTraits<rcl_interfaces::msg::Log> {
  using PubSubType = rcl_interfaces::msg::LogPubSubType;
  static constexpr const char* kName = "rcl_interfaces/msg/Log";
};

}  // namespace orchard_nav::ros
