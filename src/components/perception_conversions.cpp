#include "perception_conversions.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "orchard_nav/perception/obstacle_pipeline.hpp"
#include "sim_conversions.hpp"

namespace orchard_nav::components::perception_conversions {
namespace {

void requireFinite(double value, const char* what) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string(what) + " is not finite");
  }
}

}  // namespace

std::int64_t stampNanoseconds(const builtin_interfaces::msg::Time& stamp) {
  if (stamp.nanosec() >= 1'000'000'000u) {
    throw std::invalid_argument("header.stamp.nanosec " + std::to_string(stamp.nanosec()) +
                                " is not below 1e9");
  }
  return perception::toNanoseconds(stamp.sec(), stamp.nanosec());
}

perception::StampedPose stampedPoseFromOdometry(const nav_msgs::msg::Odometry& odometry) {
  const std::string& frame = odometry.header().frame_id();
  if (!frame.empty() && frame != kOdomFrame) {
    throw std::invalid_argument("header.frame_id is '" + frame + "', expected '" + kOdomFrame +
                                "' (this node has no tf)");
  }
  const auto& p = odometry.pose().pose().position();
  const auto& q = odometry.pose().pose().orientation();
  requireFinite(p.x(), "pose.position.x");
  requireFinite(p.y(), "pose.position.y");
  requireFinite(p.z(), "pose.position.z");
  requireFinite(q.x(), "pose.orientation.x");
  requireFinite(q.y(), "pose.orientation.y");
  requireFinite(q.z(), "pose.orientation.z");
  requireFinite(q.w(), "pose.orientation.w");
  const double norm = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w());
  if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
    throw std::invalid_argument(
        "pose.orientation is not a unit quaternion (|q| = " + std::to_string(norm) + ")");
  }
  perception::StampedPose pose;
  pose.stamp_ns = stampNanoseconds(odometry.header().stamp());
  pose.position = Eigen::Vector3d(p.x(), p.y(), p.z());
  pose.orientation = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized();
  return pose;
}

PointCloudData toPointCloudData(const sensor_msgs::msg::PointCloud2& cloud) {
  PointCloudData out;
  out.stamp_sec = cloud.header().stamp().sec();
  out.stamp_nanosec = cloud.header().stamp().nanosec();
  out.frame_id = cloud.header().frame_id();
  out.height = cloud.height();
  out.width = cloud.width();
  out.fields.reserve(cloud.fields().size());
  for (const sensor_msgs::msg::PointField& f : cloud.fields()) {
    out.fields.push_back(PointFieldData{f.name(), f.offset(), f.datatype(), f.count()});
  }
  out.is_bigendian = cloud.is_bigendian();
  out.point_step = cloud.point_step();
  out.row_step = cloud.row_step();
  out.data = cloud.data();
  out.is_dense = cloud.is_dense();
  return out;
}

sensor_msgs::msg::PointCloud2 obstacleCloudMessage(const std::vector<perception::Point3f>& points,
                                                   std::int64_t stamp_ns) {
  return sim_conversions::toPointCloud2(perception::packXyzCloud(points, stamp_ns, kOdomFrame));
}

}  // namespace orchard_nav::components::perception_conversions
