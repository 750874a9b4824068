#include "track_controller_conversions.hpp"

#include "message_conversions.hpp"

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

namespace orchard_nav::components::track_controller_conversions {
namespace {

void requireSize(std::size_t size, std::size_t max_size, const std::string& what) {
  msg_conv::requireCount(size, max_size, what, "entries", "max_waypoints");
}

std::string at(const std::string& what, std::size_t i) {
  return what + "[" + std::to_string(i) + "]";
}

}  // namespace

Pose2D poseFromOdometry(const nav_msgs::msg::Odometry& odometry) {
  try {
    return msg_conv::toPose2D(odometry.pose().pose());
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
      out.push_back(msg_conv::toPose2D(poses.poses()[i]));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(at("poses", i) + ": " + e.what());
    }
  }
  return out;
}

std::vector<double> speedsFromArray(const std_msgs::msg::Float32MultiArray& speeds,
                                    std::size_t max_speeds) {
  requireSize(speeds.data().size(), max_speeds, "speed array");
  return msg_conv::speedsFromArray(speeds);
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
          {msg_conv::toPose2D(stamped.pose()), msg_conv::toSeconds(stamped.header().stamp())});
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(at("poses", i) + ": " + e.what());
    }
  }
  return controller::missionFromTimedPath(timed);
}

std::string statusJson(const ControllerStatus& status, std::size_t max_issues) {
  nlohmann::json issues = nlohmann::json::array();
  for (std::size_t i = 0; i < status.report.issues.size() && i < max_issues; ++i) {
    const auto& issue = status.report.issues[i];
    issues.push_back({{"index", issue.index},
                      {"reason", controller::toString(issue.reason)},
                      {"message", issue.message}});
  }
  const nlohmann::json out{{"state", controller::toString(status.state)},
                           {"target", status.target},
                           {"waypoints", status.waypoints},
                           {"held", status.held},
                           {"source", status.source},
                           {"feasible", status.report.feasible()},
                           {"issues", issues},
                           {"issues_total", status.report.issues.size()}};
  return out.dump();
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

}  // namespace orchard_nav::components::track_controller_conversions
