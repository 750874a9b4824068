#include "region_filters.hpp"

#include <cmath>
#include <stdexcept>

namespace orchard_nav::perception::detail {
namespace {

bool inside(const AxisBox& box, float x, float y, float z) {
  return x >= box.min_x && x <= box.max_x && y >= box.min_y && y <= box.max_y && z >= box.min_z &&
         z <= box.max_z;
}

bool isDisabled(const AxisBox& box) {
  return box.min_x == 0.0 && box.max_x == 0.0 && box.min_y == 0.0 && box.max_y == 0.0 &&
         box.min_z == 0.0 && box.max_z == 0.0;
}

}  // namespace

Eigen::Isometry3d mountingTransform(const MountingPose& mounting) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(mounting.yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(mounting.pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(mounting.roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(mounting.x, mounting.y, mounting.z);
  return t;
}

void transformAndCrop(const std::vector<Point3f>& in, const Eigen::Isometry3d& transform,
                      double min_range, const AxisBox& crop, const AxisBox& self_filter,
                      std::vector<Point3f>& out) {
  out.clear();
  out.reserve(in.size());
  const Eigen::Matrix3f r = transform.linear().cast<float>();
  const Eigen::Vector3f t = transform.translation().cast<float>();
  const bool use_self_filter = !isDisabled(self_filter);
  const auto min_range_squared = static_cast<float>(min_range * min_range);
  for (const Point3f& p : in) {
    if (p.x * p.x + p.y * p.y + p.z * p.z < min_range_squared) {
      continue;
    }
    const Eigen::Vector3f q = r * Eigen::Vector3f(p.x, p.y, p.z) + t;
    if (!inside(crop, q.x(), q.y(), q.z())) {
      continue;
    }
    if (use_self_filter && inside(self_filter, q.x(), q.y(), q.z())) {
      continue;
    }
    out.push_back(Point3f{q.x(), q.y(), q.z()});
  }
}

void transformPoints(const std::vector<Point3f>& in, const Eigen::Isometry3d& transform,
                     std::vector<Point3f>& out) {
  out.resize(in.size());
  const Eigen::Matrix3d r = transform.linear();
  const Eigen::Vector3d t = transform.translation();
  for (std::size_t i = 0; i < in.size(); ++i) {
    // In double: odom coordinates can be kilometres from the origin.
    const Eigen::Vector3d q = r * Eigen::Vector3d(in[i].x, in[i].y, in[i].z) + t;
    out[i] =
        Point3f{static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z())};
  }
}

void thinScanLines(std::vector<Point3f>& points, double min_spacing) {
  if (min_spacing <= 0.0 || points.empty()) {
    return;
  }
  const auto spacing_squared = static_cast<float>(min_spacing * min_spacing);
  std::size_t kept = 1;  // the first point is always kept
  Point3f last = points.front();
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Point3f& p = points[i];
    const float dx = p.x - last.x;
    const float dy = p.y - last.y;
    const float dz = p.z - last.z;
    if (dx * dx + dy * dy + dz * dz >= spacing_squared) {
      last = p;
      points[kept++] = p;
    }
  }
  points.resize(kept);
}

void capPoints(std::vector<Point3f>& points, std::size_t max_points) {
  if (max_points == 0 || points.size() <= max_points) {
    return;
  }
  const std::size_t stride = (points.size() + max_points - 1) / max_points;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < points.size(); i += stride) {
    points[kept++] = points[i];
  }
  points.resize(kept);
}

}  // namespace orchard_nav::perception::detail
