#include "region_filters.hpp"

#include <cmath>
#include <stdexcept>

namespace orchard_nav::perception::detail {
namespace {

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

BaseLinkCrop::BaseLinkCrop(const Eigen::Isometry3d& transform, double min_range,
                           const AxisBox& crop, const AxisBox& self_filter)
    : rotation_(transform.linear().cast<float>()),
      translation_(transform.translation().cast<float>()),
      min_range_squared_(static_cast<float>(min_range * min_range)),
      crop_(toFloat(crop)),
      self_filter_(toFloat(self_filter)),
      use_self_filter_(!isDisabled(self_filter)) {}

BaseLinkCrop::Box BaseLinkCrop::toFloat(const AxisBox& box) {
  return Box{static_cast<float>(box.min_x), static_cast<float>(box.max_x),
             static_cast<float>(box.min_y), static_cast<float>(box.max_y),
             static_cast<float>(box.min_z), static_cast<float>(box.max_z)};
}

void transformAndCrop(const std::vector<Point3f>& in, const Eigen::Isometry3d& transform,
                      double min_range, const AxisBox& crop, const AxisBox& self_filter,
                      std::vector<Point3f>& out) {
  const BaseLinkCrop filter(transform, min_range, crop, self_filter);
  out.clear();
  out.reserve(in.size());
  Point3f q;
  for (const Point3f& p : in) {
    if (filter.accept(p, q)) {
      out.push_back(q);
    }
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
  if (min_spacing <= 0.0) {
    return;
  }
  ScanLineThinner thinner(min_spacing);
  std::size_t kept = 0;
  for (const Point3f& p : points) {
    if (thinner.keep(p)) {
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
