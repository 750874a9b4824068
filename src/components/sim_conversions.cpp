#include "sim_conversions.hpp"

#include "message_conversions.hpp"

#include <cmath>

namespace orchard_nav::components::sim_conversions {
namespace {

using msg_conv::toTimeMessage;
using msg_conv::yawToQuaternion;

void setDiagonal(std::array<double, 36>& covariance, const std::array<double, 6>& diagonal) {
  covariance.fill(0.0);
  for (std::size_t i = 0; i < 6; ++i) covariance[i * 6 + i] = diagonal[i];
}

std_msgs::msg::Header header(double stamp_seconds, const std::string& frame_id) {
  std_msgs::msg::Header h;
  h.stamp(toTimeMessage(stamp_seconds));
  h.frame_id(frame_id);
  return h;
}

}  // namespace

geometry_msgs::msg::Quaternion toQuaternionMessage(const Eigen::Quaterniond& q) {
  geometry_msgs::msg::Quaternion out;
  out.x(q.x());
  out.y(q.y());
  out.z(q.z());
  out.w(q.w());
  return out;
}

geometry_msgs::msg::Pose toPoseMessage(const Eigen::Isometry3d& pose) {
  geometry_msgs::msg::Pose out;
  out.position().x(pose.translation().x());
  out.position().y(pose.translation().y());
  out.position().z(pose.translation().z());
  out.orientation(toQuaternionMessage(Eigen::Quaterniond(pose.rotation()).normalized()));
  return out;
}

geometry_msgs::msg::Twist toTwistMessage(const sim::BodyTwist& twist) {
  geometry_msgs::msg::Twist out;
  out.linear().x(twist.vx);
  out.linear().y(twist.vy);
  out.linear().z(0.0);
  out.angular().x(0.0);
  out.angular().y(0.0);
  out.angular().z(twist.wz);
  return out;
}

OdometryNoise odometryNoise(const sim::LocalisationParameters& localisation) {
  OdometryNoise noise;
  noise.position_stddev =
      std::hypot(localisation.position_stddev, localisation.position_bias_stddev);
  noise.yaw_stddev = localisation.yaw_stddev;
  noise.linear_velocity_stddev = localisation.linear_velocity_stddev;
  noise.angular_velocity_stddev = localisation.angular_velocity_stddev;
  return noise;
}

nav_msgs::msg::Odometry toOdometry(const geometry_msgs::msg::Pose& pose,
                                   const sim::BodyTwist& twist, const OdometryNoise& noise,
                                   double stamp_seconds, const std::string& frame_id,
                                   const std::string& child_frame_id) {
  nav_msgs::msg::Odometry odom;
  odom.header(header(stamp_seconds, frame_id));
  odom.child_frame_id(child_frame_id);
  odom.pose().pose(pose);
  const double u = noise.unmeasured_variance;
  const double p2 = noise.position_stddev * noise.position_stddev;
  const double yaw2 = noise.yaw_stddev * noise.yaw_stddev;
  setDiagonal(odom.pose().covariance(), {p2, p2, u, u, u, yaw2});
  odom.twist().twist(toTwistMessage(twist));
  const double v2 = noise.linear_velocity_stddev * noise.linear_velocity_stddev;
  const double w2 = noise.angular_velocity_stddev * noise.angular_velocity_stddev;
  setDiagonal(odom.twist().covariance(), {v2, v2, u, u, u, w2});
  return odom;
}

tf2_msgs::msg::TFMessage toTransformMessage(const Pose2D& parent_T_child, double stamp_seconds,
                                            const std::string& parent_frame,
                                            const std::string& child_frame) {
  geometry_msgs::msg::TransformStamped t;
  t.header(header(stamp_seconds, parent_frame));
  t.child_frame_id(child_frame);
  t.transform().translation().x(parent_T_child.x);
  t.transform().translation().y(parent_T_child.y);
  t.transform().translation().z(0.0);
  t.transform().rotation(yawToQuaternion(parent_T_child.theta));
  tf2_msgs::msg::TFMessage out;
  out.transforms().push_back(t);
  return out;
}

tf2_msgs::msg::TFMessage toStaticTransformMessage(const Eigen::Isometry3d& parent_T_child,
                                                  double stamp_seconds,
                                                  const std::string& parent_frame,
                                                  const std::string& child_frame) {
  const geometry_msgs::msg::Pose pose = toPoseMessage(parent_T_child);
  geometry_msgs::msg::TransformStamped t;
  t.header(header(stamp_seconds, parent_frame));
  t.child_frame_id(child_frame);
  t.transform().translation().x(pose.position().x());
  t.transform().translation().y(pose.position().y());
  t.transform().translation().z(pose.position().z());
  t.transform().rotation(pose.orientation());
  tf2_msgs::msg::TFMessage out;
  out.transforms().push_back(t);
  return out;
}

geometry_msgs::msg::PoseStamped toPoseStamped(const geometry_msgs::msg::Pose& pose,
                                              double stamp_seconds, const std::string& frame_id) {
  geometry_msgs::msg::PoseStamped out;
  out.header(header(stamp_seconds, frame_id));
  out.pose(pose);
  return out;
}

rosgraph_msgs::msg::Clock toClockMessage(double seconds) {
  rosgraph_msgs::msg::Clock out;
  out.clock(toTimeMessage(seconds));
  return out;
}

std::optional<sim::VelocityCommand> toVelocityCommand(const geometry_msgs::msg::Twist& twist) {
  const double components[] = {twist.linear().x(),  twist.linear().y(),  twist.linear().z(),
                               twist.angular().x(), twist.angular().y(), twist.angular().z()};
  for (const double c : components) {
    if (!std::isfinite(c)) return std::nullopt;
  }
  return sim::VelocityCommand{twist.linear().x(), twist.angular().z()};
}

}  // namespace orchard_nav::components::sim_conversions
