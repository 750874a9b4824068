// rcl_interfaces: the messages of /parameter_events and the six parameter services, tied to
// their Fast DDS type supports and ROS 2 type names (as messages.hpp does for the others).
#pragma once

#include "orchard_nav/ros/messages.hpp"
#include "rcl_interfaces/msg/FloatingPointRangePubSubTypes.h"
#include "rcl_interfaces/msg/IntegerRangePubSubTypes.h"
#include "rcl_interfaces/msg/ListParametersResultPubSubTypes.h"
#include "rcl_interfaces/msg/ParameterDescriptorPubSubTypes.h"
#include "rcl_interfaces/msg/ParameterEventPubSubTypes.h"
#include "rcl_interfaces/msg/ParameterPubSubTypes.h"
#include "rcl_interfaces/msg/ParameterTypePubSubTypes.h"
#include "rcl_interfaces/msg/ParameterValuePubSubTypes.h"
#include "rcl_interfaces/msg/SetParametersResultPubSubTypes.h"
#include "rcl_interfaces/srv/DescribeParameters_RequestPubSubTypes.h"
#include "rcl_interfaces/srv/DescribeParameters_ResponsePubSubTypes.h"
#include "rcl_interfaces/srv/GetParameterTypes_RequestPubSubTypes.h"
#include "rcl_interfaces/srv/GetParameterTypes_ResponsePubSubTypes.h"
#include "rcl_interfaces/srv/GetParameters_RequestPubSubTypes.h"
#include "rcl_interfaces/srv/GetParameters_ResponsePubSubTypes.h"
#include "rcl_interfaces/srv/ListParameters_RequestPubSubTypes.h"
#include "rcl_interfaces/srv/ListParameters_ResponsePubSubTypes.h"
#include "rcl_interfaces/srv/SetParametersAtomically_RequestPubSubTypes.h"
#include "rcl_interfaces/srv/SetParametersAtomically_ResponsePubSubTypes.h"
#include "rcl_interfaces/srv/SetParameters_RequestPubSubTypes.h"
#include "rcl_interfaces/srv/SetParameters_ResponsePubSubTypes.h"

namespace orchard_nav::ros {

#define ORCHARD_NAV_RCL_MESSAGE(kind, Name)                                 \
  template <>                                                               \
  struct MessageTraits<rcl_interfaces::kind::Name> {                        \
    using PubSubType = rcl_interfaces::kind::Name##PubSubType;              \
    static constexpr const char* kName = "rcl_interfaces/" #kind "/" #Name; \
  };

ORCHARD_NAV_RCL_MESSAGE(msg, ParameterEvent)
ORCHARD_NAV_RCL_MESSAGE(srv, GetParameters_Request)
ORCHARD_NAV_RCL_MESSAGE(srv, GetParameters_Response)
ORCHARD_NAV_RCL_MESSAGE(srv, GetParameterTypes_Request)
ORCHARD_NAV_RCL_MESSAGE(srv, GetParameterTypes_Response)
ORCHARD_NAV_RCL_MESSAGE(srv, ListParameters_Request)
ORCHARD_NAV_RCL_MESSAGE(srv, ListParameters_Response)
ORCHARD_NAV_RCL_MESSAGE(srv, DescribeParameters_Request)
ORCHARD_NAV_RCL_MESSAGE(srv, DescribeParameters_Response)
ORCHARD_NAV_RCL_MESSAGE(srv, SetParameters_Request)
ORCHARD_NAV_RCL_MESSAGE(srv, SetParameters_Response)
ORCHARD_NAV_RCL_MESSAGE(srv, SetParametersAtomically_Request)
ORCHARD_NAV_RCL_MESSAGE(srv, SetParametersAtomically_Response)

#undef ORCHARD_NAV_RCL_MESSAGE

/// rcl_interfaces/srv/<Name>: the request and response types of one parameter service.
#define ORCHARD_NAV_RCL_SERVICE(Name)                                 \
  struct Name##Service {                                              \
    using Request = rcl_interfaces::srv::Name##_Request;              \
    using Response = rcl_interfaces::srv::Name##_Response;            \
    static constexpr const char* kName = "rcl_interfaces/srv/" #Name; \
  };

ORCHARD_NAV_RCL_SERVICE(GetParameters)
ORCHARD_NAV_RCL_SERVICE(GetParameterTypes)
ORCHARD_NAV_RCL_SERVICE(ListParameters)
ORCHARD_NAV_RCL_SERVICE(DescribeParameters)
ORCHARD_NAV_RCL_SERVICE(SetParameters)
ORCHARD_NAV_RCL_SERVICE(SetParametersAtomically)

#undef ORCHARD_NAV_RCL_SERVICE

}  // namespace orchard_nav::ros
