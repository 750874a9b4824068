#include "track_controller_conversions.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace orchard_nav::components {
namespace {

void requireFinite(double value, const std::string& what) {
  if (!std::isfinite(value)) throw std::invalid_argument(what + " is not finite");
}

void requireSize(std::size_t size, std::size_t max_size, const std::string& what) {
  if (size == 0) throw std::invalid_argument(what + " is empty");
  if (size > max_size) {
    throw std::invalid_argument(what + " has " + std::to_string(size) + " entries, more than " +
                                "max_waypoints = " + std::to_string(max_size));
  }
}

std::string at(const std::string& what, std::size_t i) {
  return what + "[" + std::to_string(i) + "]";
}

}  // namespace

Pose2D poseFromMessage(const geometry_msgs::msg::Pose& pose) {
  const auto& p = pose.position();
  const auto& q = pose.orientation();
  requireFinite(p.x(), "position.x");
  requireFinite(p.y(), "position.y");
  requireFinite(p.z(), "position.z");
  requireFinite(q.x(), "orientation.x");
  requireFinite(q.y(), "orientation.y");
  requireFinite(q.z(), "orientation.z");
  requireFinite(q.w(), "orientation.w");
  const double norm = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w());
  if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
    throw std::invalid_argument(
        "orientation is not a unit quaternion (|q| = " + std::to_string(norm) + ")");
  }
  return {p.x(), p.y(), yawFromQuaternion(q.x(), q.y(), q.z(), q.w())};
}

double secondsFromStamp(const builtin_interfaces::msg::Time& stamp) {
  if (stamp.nanosec() >= 1000000000u) {
    throw std::invalid_argument("stamp nanosec " + std::to_string(stamp.nanosec()) +
                                " is not below 1e9");
  }
  return static_cast<double>(stamp.sec()) + 1e-9 * static_cast<double>(stamp.nanosec());
}

Pose2D poseFromOdometry(const nav_msgs::msg::Odometry& odometry) {
  try {
    return poseFromMessage(odometry.pose().pose());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("odometry pose: ") + e.what());
  }
}

std::vector<Pose2D> posesFromPoseArray(const geometry_msgs::msg::PoseArray& poses,
                                       std::size_t max_poses) {
  requireSize(poses.poses().size(), max_poses, "pose array");
  std::vector<Pose2D> out;
  out.reserve(poses.poses().size());
  for (std::size_t i = 0; i < poses.poses().size(); ++i) {
    try {
      out.push_back(poseFromMessage(poses.poses()[i]));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(at("poses", i) + ": " + e.what());
    }
  }
  return out;
}

std::vector<double> speedsFromArray(const std_msgs::msg::Float32MultiArray& speeds,
                                    std::size_t max_speeds) {
  requireSize(speeds.data().size(), max_speeds, "speed array");
  std::vector<double> out;
  out.reserve(speeds.data().size());
  for (std::size_t i = 0; i < speeds.data().size(); ++i) {
    const double v = speeds.data()[i];
    requireFinite(v, at("speeds", i));
    if (v < 0.0) {
      throw std::invalid_argument(at("speeds", i) + " = " + std::to_string(v) +
                                  " is negative (0 means pause, the controller never reverses)");
    }
    out.push_back(v);
  }
  return out;
}

controller::Mission missionFromWaypoints(const geometry_msgs::msg::PoseArray& poses,
                                         const std_msgs::msg::Float32MultiArray& speeds,
                                         std::size_t max_waypoints) {
  const auto p = posesFromPoseArray(poses, max_waypoints);
  const auto v = speedsFromArray(speeds, max_waypoints);
  if (p.size() != v.size()) {
    throw std::invalid_argument("pose array has " + std::to_string(p.size()) +
                                " poses but the speed array has " + std::to_string(v.size()) +
                                " speeds");
  }
  return controller::Mission::fromPosesAndSpeeds(p, v);
}

controller::Mission missionFromPath(const nav_msgs::msg::Path& path, std::size_t max_poses) {
  requireSize(path.poses().size(), max_poses, "path");
  std::vector<controller::TimedPose> timed;
  timed.reserve(path.poses().size());
  for (std::size_t i = 0; i < path.poses().size(); ++i) {
    const auto& stamped = path.poses()[i];
    try {
      timed.push_back(
          {poseFromMessage(stamped.pose()), secondsFromStamp(stamped.header().stamp())});
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(at("poses", i) + ": " + e.what());
    }
  }
  return controller::missionFromTimedPath(timed);
}

geometry_msgs::msg::Twist twistFromCommand(double v, double omega) {
  geometry_msgs::msg::Twist twist;
  twist.linear().x(v);
  twist.linear().y(0.0);
  twist.linear().z(0.0);
  twist.angular().x(0.0);
  twist.angular().y(0.0);
  twist.angular().z(omega);
  return twist;
}

}  // namespace orchard_nav::components
