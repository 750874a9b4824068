#include "perception_conversions.hpp"

#include <algorithm>
#include <cmath>

#include "message_conversions.hpp"
#include "orchard_nav/perception/obstacle_pipeline.hpp"

namespace orchard_nav::components::perception_conversions {

perception::StampedPose stampedPoseFromOdometry(const nav_msgs::msg::Odometry& odometry) {
  msg_conv::requireOdomFrame(odometry.header().frame_id(), "odometry");
  const auto& pose = odometry.pose().pose();
  msg_conv::requireValidPose(pose, "pose");
  const auto& p = pose.position();
  const auto& q = pose.orientation();
  perception::StampedPose out;
  out.stamp_ns = msg_conv::toNanoseconds(odometry.header().stamp());
  out.position = Eigen::Vector3d(p.x(), p.y(), p.z());
  out.orientation = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized();
  return out;
}

sensor_msgs::msg::PointCloud2 obstacleCloudMessage(const std::vector<perception::Point3f>& points,
                                                   std::int64_t stamp_ns) {
  return msg_conv::toPointCloud2(perception::packXyzCloud(points, stamp_ns, msg_conv::kOdomFrame));
}

std::optional<perception::MountingPose> mountingFromStaticTransforms(
    const tf2_msgs::msg::TFMessage& message, const std::string& base_frame,
    const std::string& sensor_frame) {
  std::optional<perception::MountingPose> out;
  for (const auto& t : message.transforms()) {
    if (t.header().frame_id() != base_frame || t.child_frame_id() != sensor_frame) continue;
    geometry_msgs::msg::Pose pose;  // the same checks as any pose
    pose.position().x(t.transform().translation().x());
    pose.position().y(t.transform().translation().y());
    pose.position().z(t.transform().translation().z());
    pose.orientation(t.transform().rotation());
    msg_conv::requireValidPose(pose, "/tf_static " + base_frame + " -> " + sensor_frame);
    const auto& q = t.transform().rotation();
    const Eigen::Quaterniond r = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized();
    // ZYX Euler angles of R = Rz(yaw) Ry(pitch) Rx(roll), as tf2's getRPY.
    perception::MountingPose m;
    m.x = pose.position().x();
    m.y = pose.position().y();
    m.z = pose.position().z();
    m.roll = std::atan2(2.0 * (r.w() * r.x() + r.y() * r.z()),
                        1.0 - 2.0 * (r.x() * r.x() + r.y() * r.y()));
    m.pitch = std::asin(std::clamp(2.0 * (r.w() * r.y() - r.z() * r.x()), -1.0, 1.0));
    m.yaw = std::atan2(2.0 * (r.w() * r.z() + r.x() * r.y()),
                       1.0 - 2.0 * (r.y() * r.y() + r.z() * r.z()));
    out = m;
  }
  return out;
}

}  // namespace orchard_nav::components::perception_conversions
