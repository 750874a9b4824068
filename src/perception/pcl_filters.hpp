// PCL's voxel grid and radius outlier removal behind a PCL-free interface (private to the
// perception library), so that no header outside src/perception/*.cpp pulls in PCL.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "orchard_nav/perception/point3f.hpp"

namespace orchard_nav::perception::detail {

class PclFilters {
 public:
  /// @param outlier_min_neighbors 0 disables the outlier stage
  PclFilters(double voxel_size, double outlier_radius, int outlier_min_neighbors);
  ~PclFilters();
  PclFilters(const PclFilters&) = delete;
  PclFilters& operator=(const PclFilters&) = delete;

  /// Voxel-grid centroids of `points` (pcl::VoxelGrid), in place.
  void voxelize(std::vector<Point3f>& points);

  /// Drops points with fewer than min_neighbors others within the radius
  /// (PCL octree radius search), in place.
  void removeIsolated(std::vector<Point3f>& points);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orchard_nav::perception::detail
