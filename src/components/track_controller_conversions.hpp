// Message ⇄ core conversions of the track_controller node, with the validation every wire
// input gets before it can reach the controller. Pure functions, no DDS: each either returns
// the core value or throws std::invalid_argument saying what was wrong and where (index), so
// the node can count the input, warn (throttled) and ignore it. Pose, stamp and speed checks are
// the shared ones of message_conversions.hpp.
#pragma once

#include <cstddef>
#include <vector>

#include "orchard_nav/controller/feasibility.hpp"
#include "orchard_nav/controller/mission.hpp"
#include "orchard_nav/controller/track_controller.hpp"
#include "orchard_nav/geometry/pose2d.hpp"
#include "orchard_nav/ros/messages.hpp"

namespace orchard_nav::components::track_controller_conversions {

/// The robot pose of a nav_msgs/Odometry (pose.pose; twist and covariances are not used). The
/// frame_id is not checked.
/// @throws std::invalid_argument as msg_conv::toPose2D, prefixed "odometry pose: ".
Pose2D poseFromOdometry(const nav_msgs::msg::Odometry& odometry);

/// The poses of a geometry_msgs/PoseArray (/waypoints).
/// @throws std::invalid_argument if it is empty, has more than `max_poses`, or a pose is bad
///         (msg_conv::toPose2D, prefixed "poses[i]: ").
std::vector<Pose2D> posesFromPoseArray(const geometry_msgs::msg::PoseArray& poses,
                                       std::size_t max_poses);

/// The speeds of a std_msgs/Float32MultiArray (/waypoint_speeds) [m/s]; the layout is ignored
/// (a flat array, as `ros2 topic pub` writes it).
/// @throws std::invalid_argument if it is empty, has more than `max_speeds`, or a speed is
///         negative or not finite (msg_conv::speedsFromArray).
std::vector<double> speedsFromArray(const std_msgs::msg::Float32MultiArray& speeds,
                                    std::size_t max_speeds);

/// A mission from a PoseArray and its speeds array (Mission::fromPosesAndSpeeds after the
/// checks above). @throws std::invalid_argument if either is bad or their lengths differ.
controller::Mission missionFromWaypoints(const geometry_msgs::msg::PoseArray& poses,
                                         const std_msgs::msg::Float32MultiArray& speeds,
                                         std::size_t max_waypoints);

/// A mission from a nav_msgs/Path (/local_plan) whose pose stamps are planned times:
/// controller::missionFromTimedPath, speed = ds / dt.
/// @throws std::invalid_argument if the path is empty, has more than `max_poses`, a pose or
///         stamp is bad (msg_conv::toPose2D, msg_conv::toSeconds, prefixed "poses[i]: "), or
///         the stamps are not strictly increasing.
controller::Mission missionFromPath(const nav_msgs::msg::Path& path, std::size_t max_poses);

/// What ~/status reports: the controller's state and the feasibility of the mission it holds.
struct ControllerStatus {
  controller::State state = controller::State::kIdle;
  std::size_t target = 0;                ///< waypoint being driven to (0 without a mission)
  std::size_t waypoints = 0;             ///< waypoints of the mission as driven (0 without one)
  bool held = false;                     ///< stopped by ~/stop (or autostart off) until ~/start
  std::string source;                    ///< "/local_plan", "/waypoints" or "" (none)
  controller::FeasibilityReport report;  ///< of the latest mission (empty: feasible)
};

/// The status as one JSON object, the text of the latched std_msgs/String ~/status:
/// {"state": "goto", "target": 3, "waypoints": 12, "held": false, "source": "/waypoints",
///  "feasible": false, "issues": [{"index": 5, "reason": "turn_too_tight", "message": "…"}]}
/// (issues capped at max_issues; "issues_total" gives the full count).
std::string statusJson(const ControllerStatus& status, std::size_t max_issues = 50);

/// geometry_msgs/Twist with linear.x = v and angular.z = omega, every other field 0.
geometry_msgs::msg::Twist twistFromCommand(double v, double omega);

}  // namespace orchard_nav::components::track_controller_conversions
