// A middleware-free mirror of sensor_msgs/msg/PointCloud2, so that the core libraries
// (perception decodes it, the simulator produces it) never include DDS code. The components
// copy between this struct and the generated DDS type field by field.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace orchard_nav {

/// sensor_msgs/msg/PointField, with the datatype constants of the ROS message.
struct PointFieldData {
  static constexpr std::uint8_t kInt8 = 1;
  static constexpr std::uint8_t kUint8 = 2;
  static constexpr std::uint8_t kInt16 = 3;
  static constexpr std::uint8_t kUint16 = 4;
  static constexpr std::uint8_t kInt32 = 5;
  static constexpr std::uint8_t kUint32 = 6;
  static constexpr std::uint8_t kFloat32 = 7;
  static constexpr std::uint8_t kFloat64 = 8;

  std::string name;
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;
  std::uint32_t count = 1;
};

/// sensor_msgs/msg/PointCloud2 without the header's middleware types: the stamp is split into
/// seconds and nanoseconds exactly as builtin_interfaces/msg/Time holds it.
struct PointCloudData {
  std::int32_t stamp_sec = 0;
  std::uint32_t stamp_nanosec = 0;
  std::string frame_id;
  std::uint32_t height = 0;
  std::uint32_t width = 0;
  std::vector<PointFieldData> fields;
  bool is_bigendian = false;
  std::uint32_t point_step = 0;
  std::uint32_t row_step = 0;
  std::vector<std::uint8_t> data;
  bool is_dense = false;
};

}  // namespace orchard_nav
