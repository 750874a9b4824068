// Message ⇄ core conversions of the planner node, with the validation every wire input gets
// before it can reach planner::LocalPlanner. Pure functions, no DDS entity: each returns the core
// value or throws std::invalid_argument saying what was wrong (field, index), so the node can
// count the input, warn (throttled) and ignore it. Tested in test/components/planner_*_test.cpp.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "message_conversions.hpp"
#include "orchard_nav/geometry/pose2d.hpp"
#include "orchard_nav/planner/planning_types.hpp"
#include "orchard_nav/ros/messages.hpp"

namespace orchard_nav::components::planner_conversions {

/// The planning frame (REP 105): msg_conv::kOdomFrame. Inputs in another frame are refused (the
/// node has no tf); an empty frame_id is taken to mean this frame (msg_conv::requireOdomFrame).
inline constexpr const char* kPlanningFrame = msg_conv::kOdomFrame;

/// The robot state of a nav_msgs/Odometry.
struct RobotState {
  Pose2D pose;         ///< pose.pose projected to the plane: (x, y, yaw)
  double speed = 0.0;  ///< twist.twist.linear.x, forward speed in base_link [m/s]
};

/// @throws std::invalid_argument as msg_conv::planarPoseFromOdometry (frame, finite pose, unit
/// quaternion), or if twist.linear.x is not finite.
RobotState robotStateFromOdometry(const nav_msgs::msg::Odometry& odometry);

/// The task path given to the planner: points in the planning frame and, for /waypoints, one
/// speed per point (empty: the planner's nominal_speed).
struct TaskPath {
  std::vector<Eigen::Vector2d> points;
  std::vector<double> speeds;
};

/// The positions of a nav_msgs/Path (/plan); orientations and stamps are not used.
/// @throws std::invalid_argument if it is empty, longer than `max_poses`, in another frame, or a
/// position is not finite (naming the index).
TaskPath taskPathFromPath(const nav_msgs::msg::Path& path, std::size_t max_poses);

/// The positions of a geometry_msgs/PoseArray (/waypoints) with the speeds of its
/// std_msgs/Float32MultiArray (/waypoint_speeds, one per pose, m/s, 0 = pause; the layout is
/// ignored). @throws std::invalid_argument as taskPathFromPath, or if the lengths differ or a
/// speed is negative or not finite (msg_conv::speedsFromArray).
TaskPath taskPathFromWaypoints(const geometry_msgs::msg::PoseArray& poses,
                               const std_msgs::msg::Float32MultiArray& speeds,
                               std::size_t max_poses);

/// The x, y, z of an obstacle cloud, and how many points were dropped as not finite.
struct DecodedCloud {
  std::vector<Eigen::Vector3f> points;
  std::size_t non_finite = 0;
};

/// Decodes the float32 fields "x", "y", "z" of a sensor_msgs/PointCloud2 by name and offset (any
/// field order, any extra fields). The layout is validated before any byte is read: fields
/// present, FLOAT32 with count >= 1, offset + 4 <= point_step, row_step == width * point_step,
/// data.size() >= height * row_step, little-endian, width * height <= max_points, planning frame.
/// Points with a non-finite coordinate are skipped and counted. A cloud with no points is valid
/// (no obstacles in view).
/// @throws std::invalid_argument naming the first violated rule, or if every point of a
/// non-empty cloud is non-finite.
DecodedCloud decodeObstacleCloud(const sensor_msgs::msg::PointCloud2& cloud,
                                 std::size_t max_points);

/// /local_plan: one PoseStamped per sample in kPlanningFrame, stamp = sample.t (already absolute:
/// request time + time along the trajectory), orientation = yaw sample.theta, z = 0. The header
/// stamp is `stamp`. @throws std::invalid_argument if a time is not representable.
nav_msgs::msg::Path localPlanMessage(const std::vector<planner::TrajectorySample>& samples,
                                     double stamp);

/// /guide_path: the points in kPlanningFrame, each oriented along the segment leaving it (the last
/// along the one reaching it), every pose stamped `stamp`.
nav_msgs::msg::Path guidePathMessage(const std::vector<Eigen::Vector2d>& points, double stamp);

}  // namespace orchard_nav::components::planner_conversions
