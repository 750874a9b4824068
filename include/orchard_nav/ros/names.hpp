// ROS 2 name resolution and remapping, and the DDS topic names rmw_fastrtps derives from
// ROS names (`rt/`, `rq/…Request`, `rr/…Reply`).
#pragma once

#include <string>
#include <vector>

#include "orchard_nav/ros/ros_args.hpp"

namespace orchard_nav::ros {

/// Whether `name` is a valid ROS node name (letters, digits, '_'; not starting with a digit).
bool isValidNodeName(const std::string& name);

/// Normalises a namespace to an absolute one without trailing '/', "/" for the root.
/// @throws std::invalid_argument for invalid characters.
std::string normaliseNamespace(const std::string& ns);

/// Resolves a topic or service name: absolute names stay, `~/x` becomes `/ns/node/x`,
/// relative names go under the namespace. @throws std::invalid_argument if invalid.
std::string resolveName(const std::string& name, const std::string& node_namespace,
                        const std::string& node_name);

/// Applies the first matching remap rule (both sides resolved like topic names) to an already
/// resolved name; rules for `__node`/`__ns` and for other nodes are skipped.
std::string remapName(const std::string& resolved, const std::vector<RemapRule>& rules,
                      const std::string& node_namespace, const std::string& node_name);

inline std::string topicToDds(const std::string& resolved) { return "rt" + resolved; }
inline std::string serviceRequestToDds(const std::string& resolved) {
  return "rq" + resolved + "Request";
}
inline std::string serviceReplyToDds(const std::string& resolved) {
  return "rr" + resolved + "Reply";
}

}  // namespace orchard_nav::ros
