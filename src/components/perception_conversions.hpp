// Message ⇄ core conversions of the perception node. Pure functions, no DDS entity, tested in
// test/components/perception_conversions_test.cpp. The cloud itself is not validated here:
// perception::decodeXyz validates its layout (inside ObstaclePipeline::process) before reading
// a byte, so the node rejects a malformed cloud with the decoder's reason.
#pragma once

#include <cstdint>
#include <vector>

#include "orchard_nav/geometry/point_cloud_data.hpp"
#include "orchard_nav/perception/point3f.hpp"
#include "orchard_nav/perception/pose_buffer.hpp"
#include "orchard_nav/ros/messages.hpp"

namespace orchard_nav::components::perception_conversions {

/// The frame /obstacle_points is published in and /odom poses must be given in (REP 105). An
/// empty Odometry frame_id is taken to mean this frame.
inline constexpr const char* kOdomFrame = "odom";

/// An orientation is accepted when | |q| - 1 | <= this (float round trips stay far inside).
inline constexpr double kQuaternionNormTolerance = 1e-3;

/// builtin_interfaces/Time as nanoseconds, sec * 1e9 + nanosec (exact).
/// @throws std::invalid_argument if nanosec >= 1e9 (not a normalised time).
std::int64_t stampNanoseconds(const builtin_interfaces::msg::Time& stamp);

/// The pose of base_link in odom at the message's stamp (pose.pose; twist and covariances are
/// not used), with its quaternion normalised.
/// @throws std::invalid_argument if the frame is neither empty nor kOdomFrame, the stamp is not
///         normalised, a position or quaternion component is not finite, or | |q| - 1 | exceeds
///         kQuaternionNormTolerance.
perception::StampedPose stampedPoseFromOdometry(const nav_msgs::msg::Odometry& odometry);

/// The same header, layout, fields and bytes as a PointCloudData, field by field (the inverse
/// of sim_conversions::toPointCloud2). Copies the data; nothing is checked.
PointCloudData toPointCloudData(const sensor_msgs::msg::PointCloud2& cloud);

/// /obstacle_points: the points as x, y, z FLOAT32 (point_step 12, height 1, little-endian,
/// is_dense) in kOdomFrame, stamped `stamp_ns` (perception::packXyzCloud, then
/// sim_conversions::toPointCloud2).
sensor_msgs::msg::PointCloud2 obstacleCloudMessage(const std::vector<perception::Point3f>& points,
                                                   std::int64_t stamp_ns);

}  // namespace orchard_nav::components::perception_conversions
