#include "message_conversions.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace orchard_nav::components::msg_conv {
namespace {

void requireFinite(double value, const std::string& what) {
  if (!std::isfinite(value)) throw std::invalid_argument(what + " is not finite");
}

std::string field(const std::string& what, const char* name) {
  return what.empty() ? std::string(name) : what + "." + name;
}

std::string at(const std::string& what, std::size_t i) {
  return what + "[" + std::to_string(i) + "]";
}

}  // namespace

void requireOdomFrame(const std::string& frame_id, const std::string& what) {
  if (!frame_id.empty() && frame_id != kOdomFrame) {
    throw std::invalid_argument(what + " is in frame '" + frame_id + "', expected frame_id '" +
                                kOdomFrame + "' or empty (this node has no tf)");
  }
}

geometry_msgs::msg::Quaternion yawToQuaternion(double yaw) {
  geometry_msgs::msg::Quaternion q;
  q.x(0.0);
  q.y(0.0);
  q.z(std::sin(0.5 * yaw));
  q.w(std::cos(0.5 * yaw));
  return q;
}

geometry_msgs::msg::Pose toPoseMessage(const Pose2D& pose) {
  geometry_msgs::msg::Pose out;
  out.position().x(pose.x);
  out.position().y(pose.y);
  out.position().z(0.0);
  out.orientation(yawToQuaternion(pose.theta));
  return out;
}

void requireValidPose(const geometry_msgs::msg::Pose& pose, const std::string& what) {
  const auto& p = pose.position();
  const auto& q = pose.orientation();
  requireFinite(p.x(), field(what, "position.x"));
  requireFinite(p.y(), field(what, "position.y"));
  requireFinite(p.z(), field(what, "position.z"));
  requireFinite(q.x(), field(what, "orientation.x"));
  requireFinite(q.y(), field(what, "orientation.y"));
  requireFinite(q.z(), field(what, "orientation.z"));
  requireFinite(q.w(), field(what, "orientation.w"));
  const double norm = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w());
  if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
    throw std::invalid_argument(field(what, "orientation") +
                                " is not a unit quaternion (|q| = " + std::to_string(norm) + ")");
  }
}

Pose2D toPose2D(const geometry_msgs::msg::Pose& pose, const std::string& what) {
  requireValidPose(pose, what);
  const auto& q = pose.orientation();
  return {pose.position().x(), pose.position().y(), yawFromQuaternion(q.x(), q.y(), q.z(), q.w())};
}

Pose2D planarPoseFromOdometry(const nav_msgs::msg::Odometry& odometry) {
  requireOdomFrame(odometry.header().frame_id(), "odometry");
  return toPose2D(odometry.pose().pose(), "pose");
}

void requireCount(std::size_t size, std::size_t max_size, const std::string& what,
                  const std::string& items, const std::string& limit_name) {
  if (size == 0) throw std::invalid_argument(what + " is empty");
  if (size > max_size) {
    throw std::invalid_argument(what + " has " + std::to_string(size) + " " + items +
                                ", more than " + limit_name + " = " + std::to_string(max_size));
  }
}

std::vector<double> speedsFromArray(const std_msgs::msg::Float32MultiArray& speeds) {
  std::vector<double> out;
  out.reserve(speeds.data().size());
  for (std::size_t i = 0; i < speeds.data().size(); ++i) {
    const double v = speeds.data()[i];
    requireFinite(v, at("speeds", i));
    if (v < 0.0) {
      throw std::invalid_argument(at("speeds", i) + " = " + std::to_string(v) +
                                  " is negative (0 means pause; nothing drives in reverse)");
    }
    out.push_back(v);
  }
  return out;
}

sensor_msgs::msg::PointCloud2 toPointCloud2(PointCloudData cloud) {
  sensor_msgs::msg::PointCloud2 out;
  out.header().stamp().sec(cloud.stamp_sec);
  out.header().stamp().nanosec(cloud.stamp_nanosec);
  out.header().frame_id(cloud.frame_id);
  out.height(cloud.height);
  out.width(cloud.width);
  out.fields().reserve(cloud.fields.size());
  for (const PointFieldData& f : cloud.fields) {
    sensor_msgs::msg::PointField field;
    field.name(f.name);
    field.offset(f.offset);
    field.datatype(f.datatype);
    field.count(f.count);
    out.fields().push_back(field);
  }
  out.is_bigendian(cloud.is_bigendian);
  out.point_step(cloud.point_step);
  out.row_step(cloud.row_step);
  out.data(std::move(cloud.data));
  out.is_dense(cloud.is_dense);
  return out;
}

PointCloudData toPointCloudData(const sensor_msgs::msg::PointCloud2& cloud) {
  PointCloudData out = toPointCloudHeader(cloud);
  out.data = cloud.data();
  return out;
}

PointCloudData toPointCloudHeader(const sensor_msgs::msg::PointCloud2& cloud) {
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
  out.is_dense = cloud.is_dense();
  return out;
}

}  // namespace orchard_nav::components::msg_conv
