// Messages the planner tests build: PointCloud2 with a chosen field layout, straight paths,
// odometry. Every value is set by hand here, so a test's expectation never comes from the code
// under test.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "orchard_nav/ros/messages.hpp"

namespace orchard_nav::test {

/// One field of a hand-made PointCloud2 layout.
struct FieldSpec {
  std::string name;
  std::uint32_t offset;
  std::uint8_t datatype = 7;  // FLOAT32
};

/// A 1-row cloud (height 1) with `point_step` bytes per point; for each point, the float of every
/// field is written at its offset: x, y, z from the point, any other field gets 99.
inline sensor_msgs::msg::PointCloud2 makeCloud(const std::vector<FieldSpec>& fields,
                                               std::uint32_t point_step,
                                               const std::vector<std::vector<float>>& xyz) {
  sensor_msgs::msg::PointCloud2 cloud;
  cloud.header().frame_id("odom");
  cloud.height(1);
  cloud.width(static_cast<std::uint32_t>(xyz.size()));
  cloud.point_step(point_step);
  cloud.row_step(point_step * cloud.width());
  cloud.is_bigendian(false);
  for (const auto& f : fields) {
    sensor_msgs::msg::PointField field;
    field.name(f.name);
    field.offset(f.offset);
    field.datatype(f.datatype);
    field.count(1);
    cloud.fields().push_back(field);
  }
  cloud.data().assign(static_cast<std::size_t>(point_step) * xyz.size(), 0);
  for (std::size_t i = 0; i < xyz.size(); ++i) {
    for (const auto& f : fields) {
      float value = 99.0f;
      if (f.name == "x") value = xyz[i][0];
      if (f.name == "y") value = xyz[i][1];
      if (f.name == "z") value = xyz[i][2];
      if (f.offset + 4 <= point_step) {
        std::memcpy(cloud.data().data() + i * point_step + f.offset, &value, 4);
      }
    }
  }
  return cloud;
}

/// The usual packed layout x, y, z at 0, 4, 8 with 16-byte points (PCL's PointXYZ padding).
inline sensor_msgs::msg::PointCloud2 makeXyzCloud(const std::vector<std::vector<float>>& xyz) {
  return makeCloud({{"x", 0}, {"y", 4}, {"z", 8}}, 16, xyz);
}

inline geometry_msgs::msg::Pose planarPose(double x, double y, double yaw = 0.0) {
  geometry_msgs::msg::Pose p;
  p.position().x(x);
  p.position().y(y);
  p.orientation().z(std::sin(0.5 * yaw));
  p.orientation().w(std::cos(0.5 * yaw));
  return p;
}

/// nav_msgs/Path in odom along +x from x0 to x1 (inclusive) every `step`.
inline nav_msgs::msg::Path straightPath(double x0, double x1, double step) {
  nav_msgs::msg::Path path;
  path.header().frame_id("odom");
  for (double x = x0; x <= x1 + 1e-9; x += step) {
    geometry_msgs::msg::PoseStamped s;
    s.header().frame_id("odom");
    s.pose(planarPose(x, 0.0));
    path.poses().push_back(s);
  }
  return path;
}

inline nav_msgs::msg::Odometry odometry(double x, double y, double yaw, double speed) {
  nav_msgs::msg::Odometry odom;
  odom.header().frame_id("odom");
  odom.child_frame_id("base_link");
  odom.pose().pose(planarPose(x, y, yaw));
  odom.twist().twist().linear().x(speed);
  return odom;
}

}  // namespace orchard_nav::test
