// Deterministic sample messages with every field set to a value that depends on `k`, so a
// field that is lost, swapped or truncated on the wire changes the comparison. Shared by the
// two-process exchange test and the Cyclone DDS interop test.
#pragma once

#include <cstdint>
#include <string>

#include "orchard_nav/ros/messages.hpp"

namespace orchard_nav::test {

inline builtin_interfaces::msg::Time sampleTime(int k) {
  builtin_interfaces::msg::Time t;
  t.sec(1700000000 + k);
  t.nanosec(123456789u + static_cast<std::uint32_t>(k));
  return t;
}
inline std_msgs::msg::Header sampleHeader(int k) {
  std_msgs::msg::Header h;
  h.stamp(sampleTime(k));
  h.frame_id("frame_" + std::to_string(k));
  return h;
}
inline geometry_msgs::msg::Vector3 sampleVector3(int k) {
  geometry_msgs::msg::Vector3 v;
  v.x(0.5 + k);
  v.y(-1.25 - k);
  v.z(3.0e-3 * (k + 1));
  return v;
}
inline geometry_msgs::msg::Point samplePoint(int k) {
  geometry_msgs::msg::Point p;
  p.x(10.0 + k);
  p.y(-20.5 + k);
  p.z(0.125 * k);
  return p;
}
inline geometry_msgs::msg::Quaternion sampleQuaternion(int k) {
  geometry_msgs::msg::Quaternion q;
  q.x(0.1 * k);
  q.y(0.2);
  q.z(-0.3);
  q.w(0.9 - 0.01 * k);
  return q;
}
inline geometry_msgs::msg::Pose samplePose(int k) {
  geometry_msgs::msg::Pose p;
  p.position(samplePoint(k));
  p.orientation(sampleQuaternion(k + 1));
  return p;
}
inline geometry_msgs::msg::PoseStamped samplePoseStamped(int k) {
  geometry_msgs::msg::PoseStamped p;
  p.header(sampleHeader(k));
  p.pose(samplePose(k + 2));
  return p;
}
inline geometry_msgs::msg::PoseArray samplePoseArray(int k) {
  geometry_msgs::msg::PoseArray a;
  a.header(sampleHeader(k));
  for (int i = 0; i < 3 + k; ++i) a.poses().push_back(samplePose(i));
  return a;
}
inline geometry_msgs::msg::PoseWithCovariance samplePoseWithCovariance(int k) {
  geometry_msgs::msg::PoseWithCovariance p;
  p.pose(samplePose(k));
  for (int i = 0; i < 36; ++i) p.covariance()[i] = 0.01 * i + k;
  return p;
}
inline geometry_msgs::msg::Twist sampleTwist(int k) {
  geometry_msgs::msg::Twist t;
  t.linear(sampleVector3(k));
  t.angular(sampleVector3(k + 7));
  return t;
}
inline geometry_msgs::msg::TwistStamped sampleTwistStamped(int k) {
  geometry_msgs::msg::TwistStamped t;
  t.header(sampleHeader(k));
  t.twist(sampleTwist(k + 1));
  return t;
}
inline geometry_msgs::msg::TwistWithCovariance sampleTwistWithCovariance(int k) {
  geometry_msgs::msg::TwistWithCovariance t;
  t.twist(sampleTwist(k));
  for (int i = 0; i < 36; ++i) t.covariance()[i] = -0.5 * i - k;
  return t;
}
inline geometry_msgs::msg::Transform sampleTransform(int k) {
  geometry_msgs::msg::Transform t;
  t.translation(sampleVector3(k));
  t.rotation(sampleQuaternion(k));
  return t;
}
inline geometry_msgs::msg::TransformStamped sampleTransformStamped(int k) {
  geometry_msgs::msg::TransformStamped t;
  t.header(sampleHeader(k));
  t.child_frame_id("child_" + std::to_string(k));
  t.transform(sampleTransform(k + 3));
  return t;
}
inline nav_msgs::msg::Odometry sampleOdometry(int k) {
  nav_msgs::msg::Odometry o;
  o.header(sampleHeader(k));
  o.child_frame_id("base_link");
  o.pose(samplePoseWithCovariance(k + 1));
  o.twist(sampleTwistWithCovariance(k + 2));
  return o;
}
inline nav_msgs::msg::Path samplePath(int k) {
  nav_msgs::msg::Path p;
  p.header(sampleHeader(k));
  for (int i = 0; i < 5 + k; ++i) p.poses().push_back(samplePoseStamped(i));
  return p;
}
inline sensor_msgs::msg::PointField samplePointField(int k) {
  sensor_msgs::msg::PointField f;
  f.name("field_" + std::to_string(k));
  f.offset(4u * static_cast<std::uint32_t>(k));
  f.datatype(static_cast<std::uint8_t>(1 + k % 8));
  f.count(1u + static_cast<std::uint32_t>(k));
  return f;
}
inline sensor_msgs::msg::PointCloud2 samplePointCloud2(int k, std::uint32_t points = 1000) {
  sensor_msgs::msg::PointCloud2 c;
  c.header(sampleHeader(k));
  c.height(1);
  c.width(points);
  for (int i = 0; i < 4; ++i) c.fields().push_back(samplePointField(i));
  c.is_bigendian(false);
  c.point_step(16);
  c.row_step(16 * points);
  c.data().resize(16u * points);
  for (std::size_t i = 0; i < c.data().size(); ++i) {
    c.data()[i] = static_cast<std::uint8_t>((i * 31 + static_cast<std::size_t>(k)) & 0xff);
  }
  c.is_dense(true);
  return c;
}
inline tf2_msgs::msg::TFMessage sampleTFMessage(int k) {
  tf2_msgs::msg::TFMessage m;
  for (int i = 0; i < 2 + k; ++i) m.transforms().push_back(sampleTransformStamped(i));
  return m;
}
inline rosgraph_msgs::msg::Clock sampleClock(int k) {
  rosgraph_msgs::msg::Clock c;
  c.clock(sampleTime(k));
  return c;
}
inline std_msgs::msg::MultiArrayDimension sampleMultiArrayDimension(int k) {
  std_msgs::msg::MultiArrayDimension d;
  d.label("dim_" + std::to_string(k));
  d.size(3u + static_cast<std::uint32_t>(k));
  d.stride(7u * (1u + static_cast<std::uint32_t>(k)));
  return d;
}
inline std_msgs::msg::MultiArrayLayout sampleMultiArrayLayout(int k) {
  std_msgs::msg::MultiArrayLayout l;
  l.dim().push_back(sampleMultiArrayDimension(k));
  l.dim().push_back(sampleMultiArrayDimension(k + 1));
  l.data_offset(5u + static_cast<std::uint32_t>(k));
  return l;
}
inline std_msgs::msg::Float32MultiArray sampleFloat32MultiArray(int k) {
  std_msgs::msg::Float32MultiArray a;
  a.layout(sampleMultiArrayLayout(k));
  for (int i = 0; i < 6; ++i)
    a.data().push_back(0.25f * static_cast<float>(i) - static_cast<float>(k));
  return a;
}
inline std_srvs::srv::Trigger_Request sampleTriggerRequest(int k) {
  std_srvs::srv::Trigger_Request r;
  r.structure_needs_at_least_one_member(static_cast<std::uint8_t>(k));
  return r;
}
inline std_srvs::srv::Trigger_Response sampleTriggerResponse(int k) {
  std_srvs::srv::Trigger_Response r;
  r.success(k % 2 == 1);
  r.message("answer " + std::to_string(k));
  return r;
}
inline rmw_dds_common::msg::Gid sampleGid(int k) {
  rmw_dds_common::msg::Gid g;
  for (int i = 0; i < 16; ++i) g.data()[i] = static_cast<std::uint8_t>(i * 16 + k);
  return g;
}
inline rmw_dds_common::msg::NodeEntitiesInfo sampleNodeEntitiesInfo(int k) {
  rmw_dds_common::msg::NodeEntitiesInfo n;
  n.node_namespace(eprosima::fastrtps::fixed_string<256>("/ns"));
  n.node_name(eprosima::fastrtps::fixed_string<256>(("node_" + std::to_string(k)).c_str()));
  n.reader_gid_seq().push_back(sampleGid(k));
  n.writer_gid_seq().push_back(sampleGid(k + 1));
  n.writer_gid_seq().push_back(sampleGid(k + 2));
  return n;
}
inline rmw_dds_common::msg::ParticipantEntitiesInfo sampleParticipantEntitiesInfo(int k) {
  rmw_dds_common::msg::ParticipantEntitiesInfo p;
  p.gid(sampleGid(k));
  p.node_entities_info_seq().push_back(sampleNodeEntitiesInfo(k));
  return p;
}

/// Calls `f.template operator()<Message>(name, sample)` for every message type; used to
/// publish and check each one in turn. The `name` is a topic-safe short name.
template <typename F>
void forEachSampleType(F&& f, int k) {
  f("time", sampleTime(k));
  f("header", sampleHeader(k));
  f("multi_array_dimension", sampleMultiArrayDimension(k));
  f("multi_array_layout", sampleMultiArrayLayout(k));
  f("float32_multi_array", sampleFloat32MultiArray(k));
  f("point", samplePoint(k));
  f("quaternion", sampleQuaternion(k));
  f("vector3", sampleVector3(k));
  f("pose", samplePose(k));
  f("pose_stamped", samplePoseStamped(k));
  f("pose_array", samplePoseArray(k));
  f("pose_with_covariance", samplePoseWithCovariance(k));
  f("twist", sampleTwist(k));
  f("twist_stamped", sampleTwistStamped(k));
  f("twist_with_covariance", sampleTwistWithCovariance(k));
  f("transform", sampleTransform(k));
  f("transform_stamped", sampleTransformStamped(k));
  f("odometry", sampleOdometry(k));
  f("path", samplePath(k));
  f("point_field", samplePointField(k));
  f("point_cloud2", samplePointCloud2(k));
  f("tf_message", sampleTFMessage(k));
  f("clock", sampleClock(k));
  f("trigger_request", sampleTriggerRequest(k));
  f("trigger_response", sampleTriggerResponse(k));
  f("gid", sampleGid(k));
  f("node_entities_info", sampleNodeEntitiesInfo(k));
  f("participant_entities_info", sampleParticipantEntitiesInfo(k));
}

}  // namespace orchard_nav::test
