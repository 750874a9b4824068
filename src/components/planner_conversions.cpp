#include "planner_conversions.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>

namespace orchard_nav::components::planner_conversions {
namespace {

// The decoder copies float32 bytes as they are: it needs a little-endian host, like the wire.
static_assert(std::numeric_limits<float>::is_iec559, "IEEE 754 float32 expected");

constexpr std::uint8_t kFloat32 = 7;  // sensor_msgs/PointField FLOAT32

void fail(const std::string& message) { throw std::invalid_argument(message); }

void requireFinite(double value, const std::string& what) {
  if (!std::isfinite(value)) fail(what + " is not finite");
}

std::string at(const std::string& what, std::size_t i) {
  return what + "[" + std::to_string(i) + "]";
}

void requireCount(std::size_t size, std::size_t max_size, const std::string& what,
                  const std::string& limit_name) {
  if (size == 0) fail(what + " is empty");
  if (size > max_size) {
    fail(what + " has " + std::to_string(size) + " poses, more than " + limit_name + " = " +
         std::to_string(max_size));
  }
}

Eigen::Vector2d positionOf(const geometry_msgs::msg::Pose& pose, const std::string& what) {
  requireFinite(pose.position().x(), what + ".position.x");
  requireFinite(pose.position().y(), what + ".position.y");
  return {pose.position().x(), pose.position().y()};
}

geometry_msgs::msg::Quaternion yawQuaternion(double yaw) {
  geometry_msgs::msg::Quaternion q;
  q.z(std::sin(0.5 * yaw));
  q.w(std::cos(0.5 * yaw));
  return q;
}

bool isLittleEndianHost() {
  const std::uint16_t probe = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

/// Byte offset of the float32 field `name`, after checking its type and that it fits the point.
std::uint32_t floatFieldOffset(const sensor_msgs::msg::PointCloud2& cloud, const char* name) {
  for (const auto& field : cloud.fields()) {
    if (field.name() != name) continue;
    if (field.datatype() != kFloat32) {
      fail(std::string("field '") + name + "' has datatype " + std::to_string(field.datatype()) +
           ", expected FLOAT32 (7)");
    }
    if (field.count() < 1) fail(std::string("field '") + name + "' has count 0");
    if (static_cast<std::uint64_t>(field.offset()) + 4u > cloud.point_step()) {
      fail(std::string("field '") + name + "' at offset " + std::to_string(field.offset()) +
           " does not fit in point_step " + std::to_string(cloud.point_step()));
    }
    return field.offset();
  }
  fail(std::string("field '") + name + "' is missing");
  return 0;  // not reached
}

float readFloat(const std::uint8_t* bytes) {
  float value;
  std::memcpy(&value, bytes, sizeof value);
  return value;
}

}  // namespace

double toSeconds(const builtin_interfaces::msg::Time& stamp) {
  if (stamp.nanosec() >= 1000000000u) {
    fail("stamp nanosec " + std::to_string(stamp.nanosec()) + " is not below 1e9");
  }
  return static_cast<double>(stamp.sec()) + 1e-9 * static_cast<double>(stamp.nanosec());
}

builtin_interfaces::msg::Time toTimeMessage(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0 || seconds >= 2147483648.0) {
    fail("time " + std::to_string(seconds) + " s is not in [0, 2^31) s");
  }
  const auto ns = static_cast<std::int64_t>(std::llround(seconds * 1e9));
  builtin_interfaces::msg::Time t;
  t.sec(static_cast<std::int32_t>(ns / 1000000000));
  t.nanosec(static_cast<std::uint32_t>(ns % 1000000000));
  return t;
}

void requirePlanningFrame(const std::string& frame_id, const std::string& what) {
  if (!frame_id.empty() && frame_id != kPlanningFrame) {
    fail(what + " is in frame '" + frame_id + "', expected '" + kPlanningFrame +
         "' (the planner does not transform)");
  }
}

RobotState robotStateFromOdometry(const nav_msgs::msg::Odometry& odometry) {
  requirePlanningFrame(odometry.header().frame_id(), "odometry");
  const auto& pose = odometry.pose().pose();
  const auto& q = pose.orientation();
  const Eigen::Vector2d p = positionOf(pose, "pose");
  requireFinite(q.x(), "pose.orientation.x");
  requireFinite(q.y(), "pose.orientation.y");
  requireFinite(q.z(), "pose.orientation.z");
  requireFinite(q.w(), "pose.orientation.w");
  const double norm = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w());
  if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
    fail("pose.orientation is not a unit quaternion (|q| = " + std::to_string(norm) + ")");
  }
  const double speed = odometry.twist().twist().linear().x();
  requireFinite(speed, "twist.linear.x");
  return {{p.x(), p.y(), yawFromQuaternion(q.x(), q.y(), q.z(), q.w())}, speed};
}

TaskPath taskPathFromPath(const nav_msgs::msg::Path& path, std::size_t max_poses) {
  requirePlanningFrame(path.header().frame_id(), "path");
  requireCount(path.poses().size(), max_poses, "path", "max_path_poses");
  TaskPath out;
  out.points.reserve(path.poses().size());
  for (std::size_t i = 0; i < path.poses().size(); ++i) {
    const auto& stamped = path.poses()[i];
    requirePlanningFrame(stamped.header().frame_id(), at("poses", i));
    out.points.push_back(positionOf(stamped.pose(), at("poses", i)));
  }
  return out;
}

TaskPath taskPathFromWaypoints(const geometry_msgs::msg::PoseArray& poses,
                               const std_msgs::msg::Float32MultiArray& speeds,
                               std::size_t max_poses) {
  requirePlanningFrame(poses.header().frame_id(), "waypoints");
  requireCount(poses.poses().size(), max_poses, "waypoints", "max_path_poses");
  if (speeds.data().size() != poses.poses().size()) {
    fail("waypoints has " + std::to_string(poses.poses().size()) +
         " poses but waypoint_speeds has " + std::to_string(speeds.data().size()) + " speeds");
  }
  TaskPath out;
  out.points.reserve(poses.poses().size());
  out.speeds.reserve(poses.poses().size());
  for (std::size_t i = 0; i < poses.poses().size(); ++i) {
    out.points.push_back(positionOf(poses.poses()[i], at("poses", i)));
    const double v = speeds.data()[i];
    if (!std::isfinite(v) || v < 0.0) {
      fail(at("speeds", i) + " = " + std::to_string(v) + " is not finite and >= 0");
    }
    out.speeds.push_back(v);
  }
  return out;
}

DecodedCloud decodeObstacleCloud(const sensor_msgs::msg::PointCloud2& cloud,
                                 std::size_t max_points) {
  requirePlanningFrame(cloud.header().frame_id(), "cloud");
  if (cloud.is_bigendian()) fail("cloud is big-endian (only little-endian is decoded)");
  if (!isLittleEndianHost()) fail("this host is big-endian: the decoder needs little-endian");
  const std::uint64_t width = cloud.width();
  const std::uint64_t height = cloud.height();
  const std::uint64_t n = width * height;  // both < 2^32: no overflow in 64 bits
  if (n > max_points) {
    fail("cloud has " + std::to_string(n) + " points (" + std::to_string(width) + " x " +
         std::to_string(height) + "), more than max_cloud_points = " + std::to_string(max_points));
  }
  const std::array<std::uint32_t, 3> offsets{
      floatFieldOffset(cloud, "x"), floatFieldOffset(cloud, "y"), floatFieldOffset(cloud, "z")};
  const std::uint64_t point_step = cloud.point_step();
  const std::uint64_t row_step = cloud.row_step();
  if (row_step != width * point_step) {
    fail("row_step " + std::to_string(row_step) +
         " != width * point_step = " + std::to_string(width * point_step));
  }
  if (cloud.data().size() < height * row_step) {
    fail("data has " + std::to_string(cloud.data().size()) +
         " bytes, fewer than height * row_step = " + std::to_string(height * row_step));
  }
  DecodedCloud out;
  out.points.reserve(static_cast<std::size_t>(n));
  const std::uint8_t* data = cloud.data().data();
  for (std::uint64_t row = 0; row < height; ++row) {
    for (std::uint64_t col = 0; col < width; ++col) {
      // offset + 4 <= point_step and (row, col) inside height x width: inside height * row_step.
      const std::uint8_t* point = data + row * row_step + col * point_step;
      const Eigen::Vector3f p(readFloat(point + offsets[0]), readFloat(point + offsets[1]),
                              readFloat(point + offsets[2]));
      if (p.allFinite()) {
        out.points.push_back(p);
      } else {
        ++out.non_finite;
      }
    }
  }
  if (n > 0 && out.points.empty()) {
    fail("all " + std::to_string(n) + " points of the cloud are non-finite");
  }
  return out;
}

nav_msgs::msg::Path localPlanMessage(const std::vector<planner::TrajectorySample>& samples,
                                     double stamp) {
  nav_msgs::msg::Path path;
  path.header().frame_id(kPlanningFrame);
  path.header().stamp(toTimeMessage(stamp));
  path.poses().reserve(samples.size());
  for (const auto& s : samples) {
    geometry_msgs::msg::PoseStamped pose;
    pose.header().frame_id(kPlanningFrame);
    pose.header().stamp(toTimeMessage(s.t));
    pose.pose().position().x(s.x);
    pose.pose().position().y(s.y);
    pose.pose().orientation(yawQuaternion(s.theta));
    path.poses().push_back(std::move(pose));
  }
  return path;
}

nav_msgs::msg::Path guidePathMessage(const std::vector<Eigen::Vector2d>& points, double stamp) {
  nav_msgs::msg::Path path;
  path.header().frame_id(kPlanningFrame);
  path.header().stamp(toTimeMessage(stamp));
  path.poses().reserve(points.size());
  double yaw = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i + 1 < points.size()) {
      const Eigen::Vector2d d = points[i + 1] - points[i];
      if (d.squaredNorm() > 0.0) yaw = std::atan2(d.y(), d.x());
    }
    geometry_msgs::msg::PoseStamped pose;
    pose.header() = path.header();
    pose.pose().position().x(points[i].x());
    pose.pose().position().y(points[i].y());
    pose.pose().orientation(yawQuaternion(yaw));
    path.poses().push_back(std::move(pose));
  }
  return path;
}

}  // namespace orchard_nav::components::planner_conversions
