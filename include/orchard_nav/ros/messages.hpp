// Type traits that tie each generated message class to its Fast DDS type support and its
// ROS 2 type name; the only place that lists the generated headers.
#pragma once

#include "builtin_interfaces/msg/TimePubSubTypes.h"
#include "geometry_msgs/msg/PointPubSubTypes.h"
#include "geometry_msgs/msg/PoseArrayPubSubTypes.h"
#include "geometry_msgs/msg/PosePubSubTypes.h"
#include "geometry_msgs/msg/PoseStampedPubSubTypes.h"
#include "geometry_msgs/msg/PoseWithCovariancePubSubTypes.h"
#include "geometry_msgs/msg/QuaternionPubSubTypes.h"
#include "geometry_msgs/msg/TransformPubSubTypes.h"
#include "geometry_msgs/msg/TransformStampedPubSubTypes.h"
#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "geometry_msgs/msg/TwistStampedPubSubTypes.h"
#include "geometry_msgs/msg/TwistWithCovariancePubSubTypes.h"
#include "geometry_msgs/msg/Vector3PubSubTypes.h"
#include "nav_msgs/msg/OdometryPubSubTypes.h"
#include "nav_msgs/msg/PathPubSubTypes.h"
#include "rmw_dds_common/msg/GidPubSubTypes.h"
#include "rmw_dds_common/msg/NodeEntitiesInfoPubSubTypes.h"
#include "rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h"
#include "rosgraph_msgs/msg/ClockPubSubTypes.h"
#include "sensor_msgs/msg/PointCloud2PubSubTypes.h"
#include "sensor_msgs/msg/PointFieldPubSubTypes.h"
#include "std_msgs/msg/Float32MultiArrayPubSubTypes.h"
#include "std_msgs/msg/HeaderPubSubTypes.h"
#include "std_msgs/msg/MultiArrayDimensionPubSubTypes.h"
#include "std_msgs/msg/MultiArrayLayoutPubSubTypes.h"
#include "std_msgs/msg/StringPubSubTypes.h"
#include "std_srvs/srv/Trigger_RequestPubSubTypes.h"
#include "std_srvs/srv/Trigger_ResponsePubSubTypes.h"
#include "tf2_msgs/msg/TFMessagePubSubTypes.h"

namespace orchard_nav::ros {

/// Specialised for every message: `PubSubType` (Fast DDS type support) and `kName`
/// (`pkg/msg/Name`, the key into msgs::builtinTypes()).
template <typename Message>
struct MessageTraits;

#define ORCHARD_NAV_MESSAGE(pkg, kind, Name)                       \
  template <>                                                      \
  struct MessageTraits<pkg::kind::Name> {                          \
    using PubSubType = pkg::kind::Name##PubSubType;                \
    static constexpr const char* kName = #pkg "/" #kind "/" #Name; \
  };

ORCHARD_NAV_MESSAGE(builtin_interfaces, msg, Time)
ORCHARD_NAV_MESSAGE(std_msgs, msg, Header)
ORCHARD_NAV_MESSAGE(std_msgs, msg, MultiArrayDimension)
ORCHARD_NAV_MESSAGE(std_msgs, msg, MultiArrayLayout)
ORCHARD_NAV_MESSAGE(std_msgs, msg, Float32MultiArray)
ORCHARD_NAV_MESSAGE(std_msgs, msg, String)
ORCHARD_NAV_MESSAGE(geometry_msgs, msg, Point)
ORCHARD_NAV_MESSAGE(geometry_msgs, msg, Quaternion)
ORCHARD_NAV_MESSAGE(geometry_msgs, msg, Vector3)
ORCHARD_NAV_MESSAGE(geometry_msgs, msg, Pose)
ORCHARD_NAV_MESSAGE(geometry_msgs, msg, PoseStamped)
ORCHARD_NAV_MESSAGE(geometry_msgs, msg, PoseArray)
ORCHARD_NAV_MESSAGE(geometry_msgs, msg, PoseWithCovariance)
ORCHARD_NAV_MESSAGE(geometry_msgs, msg, Twist)
ORCHARD_NAV_MESSAGE(geometry_msgs, msg, TwistStamped)
ORCHARD_NAV_MESSAGE(geometry_msgs, msg, TwistWithCovariance)
ORCHARD_NAV_MESSAGE(geometry_msgs, msg, Transform)
ORCHARD_NAV_MESSAGE(geometry_msgs, msg, TransformStamped)
ORCHARD_NAV_MESSAGE(nav_msgs, msg, Odometry)
ORCHARD_NAV_MESSAGE(nav_msgs, msg, Path)
ORCHARD_NAV_MESSAGE(sensor_msgs, msg, PointField)
ORCHARD_NAV_MESSAGE(sensor_msgs, msg, PointCloud2)
ORCHARD_NAV_MESSAGE(tf2_msgs, msg, TFMessage)
ORCHARD_NAV_MESSAGE(rosgraph_msgs, msg, Clock)
ORCHARD_NAV_MESSAGE(std_srvs, srv, Trigger_Request)
ORCHARD_NAV_MESSAGE(std_srvs, srv, Trigger_Response)
ORCHARD_NAV_MESSAGE(rmw_dds_common, msg, Gid)
ORCHARD_NAV_MESSAGE(rmw_dds_common, msg, NodeEntitiesInfo)
ORCHARD_NAV_MESSAGE(rmw_dds_common, msg, ParticipantEntitiesInfo)

#undef ORCHARD_NAV_MESSAGE

/// std_srvs/srv/Trigger: the request and response members and the service's type name.
struct TriggerService {
  using Request = std_srvs::srv::Trigger_Request;
  using Response = std_srvs::srv::Trigger_Response;
  static constexpr const char* kName = "std_srvs/srv/Trigger";
};

}  // namespace orchard_nav::ros
