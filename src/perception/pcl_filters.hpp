// PCL's voxel grid behind a PCL-free interface (private to the
// perception library), so that no header outside src/perception/*.cpp pulls in PCL.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "orchard_nav/perception/point3f.hpp"

namespace orchard_nav::perception::detail {

class PclFilters {
 public:
  explicit PclFilters(double voxel_size);
  ~PclFilters();
  PclFilters(const PclFilters&) = delete;
  PclFilters& operator=(const PclFilters&) = delete;

  /// Voxel-grid centroids of `points` (pcl::VoxelGrid), in place.
  void voxelize(std::vector<Point3f>& points);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orchard_nav::perception::detail
