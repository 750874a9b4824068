#include "planner_conversions.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace orchard_nav::components::planner_conversions {
namespace {

using msg_conv::requireCount;
using msg_conv::requireOdomFrame;
using msg_conv::toPoseMessage;
using msg_conv::toTimeMessage;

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

Eigen::Vector2d positionOf(const geometry_msgs::msg::Pose& pose, const std::string& what) {
  requireFinite(pose.position().x(), what + ".position.x");
  requireFinite(pose.position().y(), what + ".position.y");
  return {pose.position().x(), pose.position().y()};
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

RobotState robotStateFromOdometry(const nav_msgs::msg::Odometry& odometry) {
  const Pose2D pose = msg_conv::planarPoseFromOdometry(odometry);
  const double speed = odometry.twist().twist().linear().x();
  requireFinite(speed, "twist.linear.x");
  return {pose, speed};
}

TaskPath taskPathFromPath(const nav_msgs::msg::Path& path, std::size_t max_poses) {
  requireOdomFrame(path.header().frame_id(), "path");
  requireCount(path.poses().size(), max_poses, "path", "poses", "max_path_poses");
  TaskPath out;
  out.points.reserve(path.poses().size());
  for (std::size_t i = 0; i < path.poses().size(); ++i) {
    const auto& stamped = path.poses()[i];
    requireOdomFrame(stamped.header().frame_id(), at("poses", i));
    out.points.push_back(positionOf(stamped.pose(), at("poses", i)));
  }
  return out;
}

TaskPath taskPathFromWaypoints(const geometry_msgs::msg::PoseArray& poses,
                               const std_msgs::msg::Float32MultiArray& speeds,
                               std::size_t max_poses) {
  requireOdomFrame(poses.header().frame_id(), "waypoints");
  requireCount(poses.poses().size(), max_poses, "waypoints", "poses", "max_path_poses");
  if (speeds.data().size() != poses.poses().size()) {
    fail("waypoints has " + std::to_string(poses.poses().size()) +
         " poses but waypoint_speeds has " + std::to_string(speeds.data().size()) + " speeds");
  }
  TaskPath out;
  out.points.reserve(poses.poses().size());
  for (std::size_t i = 0; i < poses.poses().size(); ++i) {
    out.points.push_back(positionOf(poses.poses()[i], at("poses", i)));
  }
  out.speeds = msg_conv::speedsFromArray(speeds);
  return out;
}

DecodedCloud decodeObstacleCloud(const sensor_msgs::msg::PointCloud2& cloud,
                                 std::size_t max_points) {
  requireOdomFrame(cloud.header().frame_id(), "cloud");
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
    pose.pose(toPoseMessage(Pose2D{s.x, s.y, s.theta}));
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
    pose.pose(toPoseMessage(Pose2D{points[i].x(), points[i].y(), yaw}));
    path.poses().push_back(std::move(pose));
  }
  return path;
}

}  // namespace orchard_nav::components::planner_conversions
