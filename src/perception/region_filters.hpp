// Cheap per-point stages that run before PCL (private to the perception library).
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "orchard_nav/perception/parameters.hpp"
#include "orchard_nav/perception/point3f.hpp"

namespace orchard_nav::perception::detail {

/// T_base_sensor from the mounting parameters.
Eigen::Isometry3d mountingTransform(const MountingPose& mounting);

/// out = { T p : p in in, |p| >= min_range, T p inside crop, T p outside self_filter }
/// (order kept). A self_filter with all bounds 0 is disabled.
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
