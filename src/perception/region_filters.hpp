// Cheap per-point stages that run before PCL (private to the perception library).
#pragma once

#include <cstdint>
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

/// Keeps the first point of each cubic cell of edge `cell_size` over `region`, using a
/// dense bitmap (one bit per cell) of which only the words set by a call are cleared after
/// it, so the cost is O(points) and independent of the region's volume.
class FirstPointDecimator {
 public:
  /// @throws std::invalid_argument if the bitmap would exceed 2^28 cells (32 MiB).
  FirstPointDecimator(double cell_size, const AxisBox& region);

  /// Filters `points` in place. @pre every point lies inside `region` (crop applied).
  void decimate(std::vector<Point3f>& points);

 private:
  std::int64_t cellIndex(const Point3f& p) const;  // -1 if outside the region

  float inverse_cell_ = 0.0F;
  float min_[3] = {0.0F, 0.0F, 0.0F};     // region minimum corner, m
  float extent_[3] = {0.0F, 0.0F, 0.0F};  // cells per axis, as float for the bounds test
  std::int64_t nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<std::uint64_t> bits_;
  std::vector<std::size_t> touched_;  // words set during the current call
};

/// Keeps every k-th point so that at most max_points remain (k = ceil(n / max_points)).
void capPoints(std::vector<Point3f>& points, std::size_t max_points);

}  // namespace orchard_nav::perception::detail
