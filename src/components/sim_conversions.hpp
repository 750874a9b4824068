// Pure conversions between the simulator core's types and the ROS messages the sim node
// publishes or consumes. No DDS entity is touched here: every function is a value → value
// mapping, unit-tested without a participant (test/components/sim_conversions_test.cpp). Time,
// planar poses and point clouds are the shared ones of message_conversions.hpp.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>

#include "orchard_nav/geometry/pose2d.hpp"
#include "orchard_nav/ros/messages.hpp"
#include "orchard_nav/sim/localisation.hpp"
#include "orchard_nav/sim/tracked_vehicle.hpp"

namespace orchard_nav::components::sim_conversions {

/// Variance written on the covariance diagonal for a degree of freedom the source does not
/// measure (z, roll, pitch of a planar localisation; vz, wx, wy of a planar twist), so that
/// a fusing filter gives it no weight. [m², rad², (m/s)², (rad/s)²]
constexpr double kUnmeasuredVariance = 1.0e6;

geometry_msgs::msg::Quaternion toQuaternionMessage(const Eigen::Quaterniond& q);

/// A 3D pose (e.g. the true base pose lifted and tilted by the terrain). The planar one is
/// msg_conv::toPoseMessage(const Pose2D&).
geometry_msgs::msg::Pose toPoseMessage(const Eigen::Isometry3d& pose);

/// /tf_static: one TransformStamped parent_frame → child_frame (a mounted sensor) stamped
/// `stamp_seconds`, as robot_state_publisher publishes a fixed joint.
tf2_msgs::msg::TFMessage toStaticTransformMessage(const Eigen::Isometry3d& parent_T_child,
                                                  double stamp_seconds,
                                                  const std::string& parent_frame,
                                                  const std::string& child_frame);

/// Body twist in a Twist message: linear (vx, vy, 0), angular (0, 0, wz).
geometry_msgs::msg::Twist toTwistMessage(const sim::BodyTwist& twist);

/// Standard deviations of a localisation source, for the Odometry covariances.
struct OdometryNoise {
  double position_stddev = 0.0;          ///< per axis x and y [m], ≥ 0
  double yaw_stddev = 0.0;               ///< [rad], ≥ 0
  double linear_velocity_stddev = 0.0;   ///< on vx and vy [m/s], ≥ 0
  double angular_velocity_stddev = 0.0;  ///< on wz [rad/s], ≥ 0
  /// Diagonal entry for the degrees of freedom not measured; 0 for ground truth, which is
  /// exact in all six.
  double unmeasured_variance = kUnmeasuredVariance;
};

/// The noise the simulated localisation adds: position σ² = σ_p² + σ_b² (white + bias).
OdometryNoise odometryNoise(const sim::LocalisationParameters& localisation);

/// nav_msgs/Odometry: header (stamp, frame_id), child_frame_id, pose, twist (in the child
/// frame, as REP 105 and nav_msgs define it), and row-major 6 × 6 covariances over
/// (x, y, z, roll, pitch, yaw) and (vx, vy, vz, wx, wy, wz): σ² on the measured diagonal
/// entries, noise.unmeasured_variance on the others, 0 off the diagonal.
nav_msgs::msg::Odometry toOdometry(const geometry_msgs::msg::Pose& pose,
                                   const sim::BodyTwist& twist, const OdometryNoise& noise,
                                   double stamp_seconds, const std::string& frame_id,
                                   const std::string& child_frame_id);

/// tf2_msgs/TFMessage with the one transform parent → child given by a planar pose.
tf2_msgs::msg::TFMessage toTransformMessage(const Pose2D& parent_T_child, double stamp_seconds,
                                            const std::string& parent_frame,
                                            const std::string& child_frame);

geometry_msgs::msg::PoseStamped toPoseStamped(const geometry_msgs::msg::Pose& pose,
                                              double stamp_seconds, const std::string& frame_id);

/// rosgraph_msgs/Clock of `seconds` (see msg_conv::toTimeMessage).
rosgraph_msgs::msg::Clock toClockMessage(double seconds);

/// The commanded (linear.x, angular.z) of a Twist; nothing when any of its six components is
/// NaN or infinite (a corrupt message must never move the robot). The other four components
/// are otherwise ignored, as a tracked chassis cannot realise them.
std::optional<sim::VelocityCommand> toVelocityCommand(const geometry_msgs::msg::Twist& twist);

}  // namespace orchard_nav::components::sim_conversions
