// Message ⇄ core conversions of the perception node. Pure functions, no DDS entity, tested in
// test/components/perception_conversions_test.cpp; time, frame, pose and PointCloud2 ⇄
// PointCloudData checks are the shared ones of message_conversions.hpp. The cloud itself is not
// validated here: perception::decodeXyz validates its layout (inside ObstaclePipeline::process)
// before reading a byte, so the node rejects a malformed cloud with the decoder's reason.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "orchard_nav/perception/parameters.hpp"
#include "orchard_nav/perception/point3f.hpp"
#include "orchard_nav/perception/pose_buffer.hpp"
#include "orchard_nav/ros/messages.hpp"

namespace orchard_nav::components::perception_conversions {

/// The pose of base_link in odom at the message's stamp (pose.pose; twist and covariances are
/// not used), with its quaternion normalised.
/// @throws std::invalid_argument if the frame is neither empty nor msg_conv::kOdomFrame, a
///         position or quaternion component is not finite, | |q| - 1 | exceeds
///         msg_conv::kQuaternionNormTolerance, or the stamp is not normalised.
perception::StampedPose stampedPoseFromOdometry(const nav_msgs::msg::Odometry& odometry);

/// /obstacle_points: the points as x, y, z FLOAT32 (point_step 12, height 1, little-endian,
/// is_dense) in msg_conv::kOdomFrame, stamped `stamp_ns` (perception::packXyzCloud, then
/// msg_conv::toPointCloud2).
sensor_msgs::msg::PointCloud2 obstacleCloudMessage(const std::vector<perception::Point3f>& points,
                                                   std::int64_t stamp_ns);

/// The mounting of `sensor_frame` in `base_frame` from a /tf_static message: the transform
/// whose header.frame_id is `base_frame` and child_frame_id `sensor_frame` (the last such one),
/// as translation and R = Rz(yaw) Ry(pitch) Rx(roll) with pitch in [-pi/2, pi/2]; nullopt when
/// the message has none.
/// @throws std::invalid_argument if that transform has a non-finite component or
///         | |q| - 1 | exceeds msg_conv::kQuaternionNormTolerance.
std::optional<perception::MountingPose> mountingFromStaticTransforms(
    const tf2_msgs::msg::TFMessage& message, const std::string& base_frame,
    const std::string& sensor_frame);

}  // namespace orchard_nav::components::perception_conversions
