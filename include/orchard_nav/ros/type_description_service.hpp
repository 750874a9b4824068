// `~/get_type_description` (type_description_interfaces/srv/GetTypeDescription), as rcl Jazzy
// serves it on every node (rcl/src/rcl/node.c, rcl_node_type_description_service_handle_request):
// the node records the type of every publisher, subscription, service and client it creates
// (rcl's node type cache, keyed by RIHS01 hash); a request is looked up by its `type_hash`
// alone (rcl ignores `type_name`) and answered with the type's REP 2011 description and, when
// `include_type_sources` is set, the sources rosidl compiles into the type support. QoS: rcl's
// default service options (rmw_qos_profile_services_default: reliable, volatile, keep last 10).
#pragma once

#include <memory>
#include <string>

#include "orchard_nav/ros/node_type_cache.hpp"
#include "orchard_nav/ros/type_description_messages.hpp"

namespace orchard_nav::ros {

template <typename Service>
class ServiceServer;
class Node;

/// rcl's answer to one request: `successful` false with rcl's failure_reason for a hash that
/// does not parse as RIHS01 ("Failed to parse type hash") or that no type of the node has
/// ("Type not currently in use by this node").
void answerTypeDescription(const NodeTypeCache& types,
                           const GetTypeDescriptionService::Request& request,
                           GetTypeDescriptionService::Response& response);

/// Whether `text` parses as rosidl_parse_type_hash_string parses it: `RIHS01_` + 64 hex digits
/// (either case).
bool isRihs01Hash(const std::string& text);

class TypeDescriptionService {
 public:
  /// Serves `~/get_type_description` on `node`. @pre node.finishParameters() has run.
  TypeDescriptionService(Node& node, const NodeTypeCache& types);
  ~TypeDescriptionService();
  TypeDescriptionService(const TypeDescriptionService&) = delete;
  TypeDescriptionService& operator=(const TypeDescriptionService&) = delete;

 private:
  std::shared_ptr<ServiceServer<GetTypeDescriptionService>> server_;
};

}  // namespace orchard_nav::ros
