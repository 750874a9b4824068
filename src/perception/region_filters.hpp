// Cheap per-point stages that run before PCL (private to the perception library).
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "orchard_nav/perception/parameters.hpp"
#include "orchard_nav/perception/point3f.hpp"

namespace orchard_nav::perception::detail {

/// T_base_sensor from the mounting parameters.
Eigen::Isometry3d mountingTransform(const MountingPose& mounting);

/// The per-point test of stage 3: |p| >= min_range, q = T p inside crop and outside
/// self_filter (a self_filter with all bounds 0 is disabled). Inline, so that the pipeline
/// applies it while decoding.
class BaseLinkCrop {
 public:
  BaseLinkCrop(const Eigen::Isometry3d& transform, double min_range, const AxisBox& crop,
               const AxisBox& self_filter);

  /// true, with q = T p in base_link, when p passes.
  bool accept(const Point3f& p, Point3f& q) const {
    if (p.x * p.x + p.y * p.y + p.z * p.z < min_range_squared_) {
      return false;
    }
    const Eigen::Vector3f v = rotation_ * Eigen::Vector3f(p.x, p.y, p.z) + translation_;
    q = Point3f{v.x(), v.y(), v.z()};
    return inside(crop_, q) && !(use_self_filter_ && inside(self_filter_, q));
  }

 private:
  struct Box {
    float min_x, max_x, min_y, max_y, min_z, max_z;
  };
  static Box toFloat(const AxisBox& box);
  static bool inside(const Box& b, const Point3f& q) {
    return q.x >= b.min_x && q.x <= b.max_x && q.y >= b.min_y && q.y <= b.max_y && q.z >= b.min_z &&
           q.z <= b.max_z;
  }

  Eigen::Matrix3f rotation_;
  Eigen::Vector3f translation_;
  float min_range_squared_;
  Box crop_;
  Box self_filter_;
  bool use_self_filter_;
};

/// Scan-line thinning of one point at a time (see thinScanLines): keep(p) is true when p lies
/// at least min_spacing from the last point kept (always for the first).
/// @pre min_spacing >= 0 (0 keeps everything)
class ScanLineThinner {
 public:
  explicit ScanLineThinner(double min_spacing)
      : spacing_squared_(static_cast<float>(min_spacing * min_spacing)) {}

  bool keep(const Point3f& p) {
    const float dx = p.x - last_.x;
    const float dy = p.y - last_.y;
    const float dz = p.z - last_.z;
    if (has_last_ && dx * dx + dy * dy + dz * dz < spacing_squared_) {
      return false;
    }
    last_ = p;
    has_last_ = true;
    return true;
  }

 private:
  float spacing_squared_;
  Point3f last_{0.0F, 0.0F, 0.0F};
  bool has_last_ = false;
};

/// out = { T p : p in in, BaseLinkCrop accepts p } (order kept).
void transformAndCrop(const std::vector<Point3f>& in, const Eigen::Isometry3d& transform,
                      double min_range, const AxisBox& crop, const AxisBox& self_filter,
                      std::vector<Point3f>& out);

/// out = in transformed by `transform` (order kept).
void transformPoints(const std::vector<Point3f>& in, const Eigen::Isometry3d& transform,
                     std::vector<Point3f>& out);

/// Scan-line thinning: walks the points in order and keeps one only if it lies at least
/// `min_spacing` from the last point kept. Decoded clouds are in scan order (ring by ring,
/// column by column), so this thins each ring where it is denser than min_spacing: the near
/// field, where 2048 columns put returns millimetres apart. One distance per point and no
/// random memory access, so it costs less than any spatial structure. Whatever the order,
/// every dropped point lies within min_spacing (<= voxel_size) of a kept one, so no surface
/// is lost; the order only decides how much is thinned. In place, order kept.
/// @pre min_spacing >= 0 (0 keeps everything)
void thinScanLines(std::vector<Point3f>& points, double min_spacing);

/// Keeps every k-th point so that at most max_points remain (k = ceil(n / max_points)).
void capPoints(std::vector<Point3f>& points, std::size_t max_points);

}  // namespace orchard_nav::perception::detail
