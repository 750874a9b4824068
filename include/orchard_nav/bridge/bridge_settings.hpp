// The bridge node's parameters (params/bridge.yaml) and their schema: one row per parameter
// drives the node's declarations, the descriptors describe_parameters serves and the generated
// table of docs/parameters.md. Every one is read-only: they shape the server and its channels,
// which are built once. No DDS and no sockets here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "orchard_nav/parameters/schema.hpp"

namespace orchard_nav::bridge {

/// The bridge node's parameters as declared; BridgeNode turns them into the Catalog's
/// BridgeParameters and the server's ServerOptions.
struct BridgeSettings {
  std::int64_t port = 8765;  ///< TCP port of the WebSocket and HTTP server; 0 = any free port
  /// Interface to listen on; "" = 0.0.0.0 with auth_token_file, 127.0.0.1 without (a bridge
  /// without authentication is reachable from this host only unless asked otherwise).
  std::string address;
  std::string auth_token_file;  ///< file holding the shared token; "" = no authentication
  std::int64_t max_clients = 8;
  std::string tls_certificate_file;  ///< with tls_private_key_file: TLS only
  std::string tls_private_key_file;
  std::vector<std::string> topics{
      "/odom",          "/sim/ground_truth", "/tf",         "/obstacle_points",
      "/ouster/points", "/local_plan",       "/guide_path", "/plan",
      "/waypoints",     "/waypoint_speeds",  "/cmd_vel"};
  std::vector<std::string> topic_types{
      "nav_msgs/msg/Odometry",       "nav_msgs/msg/Odometry",
      "tf2_msgs/msg/TFMessage",      "sensor_msgs/msg/PointCloud2",
      "sensor_msgs/msg/PointCloud2", "nav_msgs/msg/Path",
      "nav_msgs/msg/Path",           "nav_msgs/msg/Path",
      "geometry_msgs/msg/PoseArray", "std_msgs/msg/Float32MultiArray",
      "geometry_msgs/msg/Twist"};
  std::vector<std::string> topic_qos{"best_effort", "best_effort", "best_effort", "best_effort",
                                     "best_effort", "reliable",    "reliable",    "latched",
                                     "latched",     "latched",     "best_effort"};
  std::vector<std::string> client_publish_topics{"/waypoints", "/waypoint_speeds"};
  std::vector<std::string> client_publish_types{"geometry_msgs/msg/PoseArray",
                                                "std_msgs/msg/Float32MultiArray"};
  std::vector<std::string> trigger_services{"/track_controller/start", "/track_controller/stop",
                                            "/track_controller/reset"};
  std::int64_t max_message_bytes = 4 * 1024 * 1024;
  std::int64_t send_buffer_limit_bytes = 16 * 1024 * 1024;
  double service_timeout = 5.0;  ///< [s]
  std::string web_root;          ///< "" = the built-in mission page
};

/// The rows of BridgeSettings, in declaration order.
const parameters::Schema<BridgeSettings>& bridgeSettingsSchema();

/// The schema's rows and both TLS files or neither (the lists' lengths and types are checked by
/// BridgeParameters::validate when the Catalog is built).
/// @throws parameters::ParameterValueError naming the first parameter that breaks one.
void validateBridgeSettings(const BridgeSettings& settings);

}  // namespace orchard_nav::bridge
