// Message ⇄ core conversions of the track_controller node, with the validation every wire
// input gets before it can reach the controller. Pure functions, no DDS: each either returns
// the core value or throws std::invalid_argument saying what was wrong and where (index), so
// the node can count the input, warn (throttled) and ignore it.
#pragma once

#include <cstddef>
#include <vector>

#include "orchard_nav/controller/mission.hpp"
#include "orchard_nav/geometry/pose2d.hpp"
#include "orchard_nav/ros/messages.hpp"

namespace orchard_nav::components {

/// A quaternion is accepted when | |q| - 1 | <= this (float round-trips and hand-typed
/// quaternions stay well inside; a zero or unnormalised one is a bug upstream).
inline constexpr double kQuaternionNormTolerance = 1e-3;

/// Planar pose of a geometry_msgs/Pose: (x, y, yaw). Rolled or pitched poses are projected.
/// @throws std::invalid_argument if a value is not finite or the quaternion is not unit.
Pose2D poseFromMessage(const geometry_msgs::msg::Pose& pose);

/// builtin_interfaces/Time in seconds. @throws std::invalid_argument if nanosec >= 1e9.
double secondsFromStamp(const builtin_interfaces::msg::Time& stamp);

/// The robot pose of a nav_msgs/Odometry (pose.pose; twist and covariances are not used).
/// @throws std::invalid_argument as poseFromMessage.
Pose2D poseFromOdometry(const nav_msgs::msg::Odometry& odometry);

/// The poses of a geometry_msgs/PoseArray (/waypoints).
/// @throws std::invalid_argument if it is empty, has more than `max_poses`, or a pose is bad.
std::vector<Pose2D> posesFromPoseArray(const geometry_msgs::msg::PoseArray& poses,
                                       std::size_t max_poses);

/// The speeds of a std_msgs/Float32MultiArray (/waypoint_speeds) [m/s]; the layout is ignored
/// (a flat array, as `ros2 topic pub` writes it).
/// @throws std::invalid_argument if it is empty, has more than `max_speeds`, or a speed is
///         negative or not finite.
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
///         stamp is bad, or the stamps are not strictly increasing.
controller::Mission missionFromPath(const nav_msgs::msg::Path& path, std::size_t max_poses);

/// geometry_msgs/Twist with linear.x = v and angular.z = omega, every other field 0.
geometry_msgs::msg::Twist twistFromCommand(double v, double omega);

}  // namespace orchard_nav::components
