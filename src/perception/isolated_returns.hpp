// Isolated-return removal (stage 7, private to the perception library): drops every point with
// fewer than min_neighbors other points within radius.
#pragma once

#include <cstdint>
#include <vector>

#include "orchard_nav/perception/point3f.hpp"

namespace orchard_nav::perception::detail {

/// Exact fixed-radius neighbour counting over cells of edge `radius`: the points are sorted by
/// cell key (x, y, z lexicographic), so the 3 cells z-1..z+1 of one (x, y) column are one
/// contiguous run and the neighbours of a point lie in 9 runs. Counting stops at min_neighbors
/// and starts in the point's own column (found by walking out from the point's own entry), so
/// a point on a surface costs a few distances; only the others binary-search the 8 other runs.
///
/// Why not a library: pcl::search::Octree took 0.8 us per query (2.2 ms of CPU for the 2,683
/// voxels of the benchmark frame), pcl::RadiusOutlierRemoval's FLANN kd-tree ~3 us (an OpenMP
/// region per query), and nanoflann (the planner's k-d tree), built per cloud with a result set
/// that stops at min_neighbors, 0.50 ms (1.73 ms on the sim's 8,190 voxels); this takes 0.28 ms
/// (0.89 ms), thread CPU at load ~11 (bench_perception_pipeline); test_filters checks it against
/// brute force.
class IsolatedReturnFilter {
 public:
  /// @pre radius > 0; min_neighbors <= 0 disables the filter
  IsolatedReturnFilter(double radius, int min_neighbors);

  /// Keeps the points with at least min_neighbors others p' with |p' - p| <= radius, in
  /// place, order kept.
  void apply(std::vector<Point3f>& points);

 private:
  struct Entry {
    std::uint64_t key;  // cell (x, y, z), 21 bits each, x most significant
    std::uint32_t index;
  };
  int countNeighbours(std::size_t entry, const std::vector<Point3f>& points) const;

  float radius_;
  int min_neighbors_;
  std::vector<Entry> entries_;  // reused between clouds
  std::vector<char> keep_;      // reused, per point
};

}  // namespace orchard_nav::perception::detail
