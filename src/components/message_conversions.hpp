// The message ⇄ core conversions every node needs (time, poses and quaternions, the odom frame,
// waypoint speeds, point clouds), defined once. Pure functions, no DDS entity; the checked
// ones throw std::invalid_argument naming the field, so a node can count the input, warn
// (throttled) and ignore it. The per-node conversions (sim_conversions, planner_conversions,
// perception_conversions, track_controller_conversions) build on these. Tested in
// test/components/message_conversions_test.cpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "orchard_nav/geometry/point_cloud_data.hpp"
#include "orchard_nav/geometry/pose2d.hpp"
#include "orchard_nav/ros/messages.hpp"
#include "orchard_nav/ros/time.hpp"

namespace orchard_nav::components::msg_conv {

// --- Time --------------------------------------------------------------------------------

// The checked time conversions are ros::toSeconds, ros::toNanoseconds and ros::toTimeMessage
// (orchard_nav/ros/time.hpp), named here for the conversions built on them.
using ros::kNanosecondsPerSecond;
using ros::toNanoseconds;
using ros::toSeconds;
using ros::toTimeMessage;

// --- Frames ------------------------------------------------------------------------------

/// The world frame every node works in (REP 105). The nodes have no tf: an input in another
/// frame is refused, and an empty frame_id is taken to mean this frame.
inline constexpr const char* kOdomFrame = "odom";

/// @throws std::invalid_argument unless `frame_id` is empty or kOdomFrame; the message starts
///         with `what` (e.g. "odometry is in frame 'map', expected frame_id 'odom' ...").
void requireOdomFrame(const std::string& frame_id, const std::string& what);

// --- Poses and quaternions ---------------------------------------------------------------

/// An orientation is accepted when | |q| − 1 | ≤ this. Float round trips and hand-typed
/// quaternions stay well inside (|q| of a float-rounded unit quaternion is within ~1e-7 of 1);
/// a zero or unnormalised quaternion is a bug upstream and is refused.
inline constexpr double kQuaternionNormTolerance = 1e-3;

/// Rotation by `yaw` about +z: q = (0, 0, sin(yaw/2), cos(yaw/2)).
geometry_msgs::msg::Quaternion yawToQuaternion(double yaw);

/// Planar pose in a Pose message: z = 0, orientation yawToQuaternion(theta).
geometry_msgs::msg::Pose toPoseMessage(const Pose2D& pose);

/// Checks that position x, y, z and orientation x, y, z, w are finite and that
/// | |q| − 1 | ≤ kQuaternionNormTolerance.
/// @throws std::invalid_argument naming the field, prefixed with `what` and a dot when `what`
///         is not empty ("pose.position.x is not finite", "orientation is not a unit
///         quaternion (|q| = 0.000000)").
void requireValidPose(const geometry_msgs::msg::Pose& pose, const std::string& what = "");

/// Planar pose of a checked Pose message: (x, y, yaw of q, ZYX as tf2). A rolled or pitched
/// pose is projected; z is checked but dropped.
/// @throws std::invalid_argument as requireValidPose.
Pose2D toPose2D(const geometry_msgs::msg::Pose& pose, const std::string& what = "");

/// The planar pose of base_link in odom given by a nav_msgs/Odometry (pose.pose; twist and
/// covariances are not read).
/// @throws std::invalid_argument if the frame is not kOdomFrame (requireOdomFrame,
///         "odometry ...") or the pose is bad (requireValidPose, "pose.<field> ...").
Pose2D planarPoseFromOdometry(const nav_msgs::msg::Odometry& odometry);

// --- Waypoint inputs ---------------------------------------------------------------------

/// @throws std::invalid_argument if `size` is 0 ("<what> is empty") or more than `max_size`
///         ("<what> has <size> <items>, more than <limit_name> = <max_size>").
void requireCount(std::size_t size, std::size_t max_size, const std::string& what,
                  const std::string& items, const std::string& limit_name);

/// The speeds of a std_msgs/Float32MultiArray (/waypoint_speeds) [m/s, 0 = pause]; the layout
/// is ignored (a flat array, as `ros2 topic pub` writes it). The length is not checked here.
/// @throws std::invalid_argument if a speed is not finite ("speeds[i] is not finite") or
///         negative ("speeds[i] = v is negative ...").
std::vector<double> speedsFromArray(const std_msgs::msg::Float32MultiArray& speeds);

// --- Point clouds ------------------------------------------------------------------------

/// sensor_msgs/PointCloud2 holding the same header, layout, fields and bytes, field by field
/// (taken by value: pass an rvalue to move the bytes instead of copying a 1-2 MB scan).
/// Nothing is checked.
sensor_msgs::msg::PointCloud2 toPointCloud2(PointCloudData cloud);

/// The inverse of toPointCloud2: the same header, layout, fields and bytes. Copies the data;
/// nothing is checked (the cloud decoders validate the layout before reading a byte).
PointCloudData toPointCloudData(const sensor_msgs::msg::PointCloud2& cloud);

/// toPointCloudData without the bytes (data stays empty): for a reader that borrows them from
/// the message (perception::PointBytes) instead of copying a 6 MB scan.
PointCloudData toPointCloudHeader(const sensor_msgs::msg::PointCloud2& cloud);

}  // namespace orchard_nav::components::msg_conv
