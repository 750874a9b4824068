// Parsed ROS 2 interface definitions (.msg / .srv text), the single source from which
// orchard_nav derives its DDS IDL, its REP 2011 type hashes and its MCAP `ros2msg` schemas.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace orchard_nav::msgs {

/// How a field repeats: a single value, `T[N]`, `T[<=N]` or `T[]`.
enum class ArrayKind { kNone, kFixed, kBounded, kUnbounded };

/// One field of a message, e.g. `float64[36] covariance` or `string<=256 node_name`.
struct FieldSpec {
  std::string name;
  /// A primitive (`float64`, `string`, …) or a fully qualified type `pkg/msg/Name`.
  std::string type;
  ArrayKind array = ArrayKind::kNone;
  std::uint32_t array_size = 0;    ///< N of `T[N]` or `T[<=N]`, else 0.
  std::uint32_t string_bound = 0;  ///< N of `string<=N`, else 0.
  /// The default as written after the name (`1` of `float64 w 1`), empty when there is none.
  /// Not part of the hash; served in type descriptions (TypeRegistry::description()).
  std::string default_value = {};
  bool isNested() const { return type.find('/') != std::string::npos; }
};

/// A constant such as `uint8 FLOAT32 = 7`; constants are not part of the wire layout.
struct ConstantSpec {
  std::string type;
  std::string name;
  std::string value;
};

/// A message: its fully qualified name (`geometry_msgs/msg/Twist`), fields and source text.
struct MsgSpec {
  std::string type_name;
  std::vector<FieldSpec> fields;
  std::vector<ConstantSpec> constants;
  std::string text;  ///< the .msg text as written, for `ros2msg` schemas
  std::string package() const { return type_name.substr(0, type_name.find('/')); }
  std::string shortName() const { return type_name.substr(type_name.rfind('/') + 1); }
};

/// Whether `type` is one of the ROS 2 primitive field types.
bool isPrimitive(const std::string& type);

/// Parses .msg text. Relative type names resolve against `type_name`'s package and
/// `pkg/Name` becomes `pkg/msg/Name`. An empty message gets rosidl's placeholder field
/// `uint8 structure_needs_at_least_one_member`.
/// @throws std::invalid_argument naming the type and line for malformed text.
MsgSpec parseMsg(const std::string& type_name, const std::string& text);

/// A service: `<srv>_Request` and `<srv>_Response` messages split at `---`.
struct SrvSpec {
  std::string type_name;  ///< e.g. `std_srvs/srv/Trigger`
  std::string text;       ///< the .srv text as written, for type sources
  MsgSpec request;
  MsgSpec response;
};

/// Parses .srv text. @throws std::invalid_argument when `---` is missing or a half is malformed.
SrvSpec parseSrv(const std::string& type_name, const std::string& text);

}  // namespace orchard_nav::msgs
