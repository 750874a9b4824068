// A set of parsed interface definitions that answers what the wire and the recorder need:
// REP 2011 type hashes, the IDL fastddsgen compiles, and `ros2msg` schema text.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "orchard_nav/msgs/msg_spec.hpp"

namespace orchard_nav::msgs {

/// type_description_interfaces/msg/Field with its FieldType, as rosidl describes a field.
struct FieldDescription {
  std::string name;
  std::uint8_t type_id = 0;    ///< FieldType id: element id, +48 fixed, +96 bounded, +144 unbounded
  std::uint64_t capacity = 0;  ///< N of `T[N]` / `T[<=N]`
  std::uint64_t string_capacity = 0;  ///< N of `string<=N`
  std::string nested_type_name;       ///< `pkg/msg/Name` of a nested type, else empty
  /// The default as rosidl prints it (Python's str() of the parsed value: `1.0` for
  /// `float64 w 1`, `True` for `bool b true`), empty when there is none.
  std::string default_value;
};

/// type_description_interfaces/msg/IndividualTypeDescription.
struct IndividualTypeDescription {
  std::string type_name;
  std::vector<FieldDescription> fields;
};

/// type_description_interfaces/msg/TypeDescription: the type and every type it refers to,
/// sorted by name. Its REP 2011 hash (without default values) is TypeRegistry::typeHash().
struct TypeDescription {
  IndividualTypeDescription type_description;
  std::vector<IndividualTypeDescription> referenced_type_descriptions;
};

/// type_description_interfaces/msg/TypeSource.
struct TypeSource {
  std::string type_name;
  std::string encoding;           ///< `msg`, `srv`, or `implicit` (a service's members)
  std::string raw_file_contents;  ///< the file without its last newline; empty when implicit
};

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

  /// The description rosidl_generator_c compiles into the type support, which rcl serves on
  /// `~/get_type_description`. @throws std::out_of_range for an unknown type,
  /// std::invalid_argument for a default value rosidl would print but we cannot (arrays).
  TypeDescription description(const std::string& type_name) const;
  /// The sources rosidl_generator_c compiles in: the type's own first, then one per referenced
  /// type in description() order. A service is `srv` with its .srv text, its `_Request`,
  /// `_Response` and `_Event` are `implicit` and empty, a message is `msg` with its .msg text.
  std::vector<TypeSource> typeSources(const std::string& type_name) const;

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
