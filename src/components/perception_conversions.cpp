#include "perception_conversions.hpp"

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

}  // namespace orchard_nav::components::perception_conversions
