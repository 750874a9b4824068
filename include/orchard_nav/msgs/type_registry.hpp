// A set of parsed interface definitions that answers what the wire and the recorder need:
// REP 2011 type hashes, the IDL fastddsgen compiles, and `ros2msg` schema text.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "orchard_nav/msgs/msg_spec.hpp"

namespace orchard_nav::msgs {

class TypeRegistry {
 public:
  /// Adds a message. @throws std::invalid_argument if a different definition of the same
  /// type is already present.
  void addMessage(const MsgSpec& spec);
  /// Adds a service, its `_Request`/`_Response` messages and the `_Event` message rosidl
  /// generates for it (which needs `service_msgs/msg/ServiceEventInfo` to be added).
  void addService(const SrvSpec& spec);

  bool hasMessage(const std::string& type_name) const;
  /// @throws std::out_of_range naming the type when it is unknown.
  const MsgSpec& message(const std::string& type_name) const;
  std::vector<std::string> messageNames() const;

  /// Every type `type_name` refers to, directly or not, sorted by name, without itself.
  /// @throws std::out_of_range when a referenced type is missing.
  std::vector<std::string> referencedTypes(const std::string& type_name) const;

  /// The canonical JSON REP 2011 hashes: {"type_description": …,
  /// "referenced_type_descriptions": […]} formatted as Python's json.dumps with
  /// separators (', ', ': '), default values left out.
  std::string hashInputJson(const std::string& type_name) const;
  /// `RIHS01_` + lowercase hex sha256 of hashInputJson(); works for messages and services.
  std::string typeHash(const std::string& type_name) const;

  /// The message definition as ROS 2 tools store it in MCAP (`ros2msg` schema encoding):
  /// the type's own text, then for each referenced type a line of 80 '=', `MSG: pkg/Name` (as
  /// rosbag2 writes it and Foxglove parses it; the fields say `pkg/Name` too) and its text.
  std::string ros2msgDefinition(const std::string& type_name) const;

  /// OMG IDL for one message in rosidl's layout (`module pkg { module msg { struct Name`),
  /// with `#include` lines for the types it uses. With `dds_names`, the layout other DDS
  /// vendors' IDL compilers need to register the ROS 2 wire name directly
  /// (`module pkg { module msg { module dds_ { struct Name_`).
  std::string idl(const std::string& type_name, bool dds_names = false) const;

 private:
  std::map<std::string, MsgSpec> messages_;
  /// service name → the three member types of its description (request, response, event).
  std::map<std::string, SrvSpec> services_;
};

/// The registry of every interface orchard_nav speaks, built from the `.msg`/`.srv` files
/// under `idl/` that the build embeds. Parsed once, on first use.
const TypeRegistry& builtinTypes();

/// The ROS 2 DDS type name of a message or service member, `pkg::msg::dds_::Name_`.
std::string ddsTypeName(const std::string& type_name);

}  // namespace orchard_nav::msgs
