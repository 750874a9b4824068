// Ground removal for orchard floors.
//
// Method: slope-limited lower envelope on a 2D grid. Each cell's ground height m(c) is the
// k-th lowest z of its points (robust to k-1 low outliers). The ground estimate is
//   G(c) = min over cells c' of [ m(c') + tan(max_slope) * |c - c'| ]
// computed exactly for the 8-neighbour chamfer metric by two raster passes. A point is an
// obstacle iff z > G(cell) + obstacle_height.
//
// Why this and not one RANSAC plane: orchard floors are not planes over a 30 m ROI (slopes
// change, wheel ruts, raised tree rows), and a plane fit either tilts towards the dense near
// field or leaves far ground in. The envelope follows any ground whose slope is below
// max_slope, costs O(points + cells) without sampling, and stays deterministic. Where a cell
// sees no ground (a box top, a canopy), the envelope from neighbouring cells still puts G at
// the ground, so those points are kept — a per-cell min-height filter would erase them.
#pragma once

#include <cstdint>
#include <vector>

#include "orchard_nav/perception/parameters.hpp"
#include "orchard_nav/perception/point3f.hpp"

namespace orchard_nav::perception {

class GroundFilter {
 public:
  /// @param region the x/y extent the grid covers (points outside are kept untouched)
  /// @throws std::invalid_argument if the parameters are out of range or the grid would
  ///         exceed 4,194,304 cells.
  GroundFilter(const GroundParameters& parameters, const AxisBox& region);

  /// Removes the ground points from `points` (base_link frame), keeping order.
  void removeGround(std::vector<Point3f>& points);

  /// Ground height estimate G at (x, y) from the last removeGround call; +inf where no
  /// cell within reach had any point.
  float groundHeightAt(float x, float y) const;

 private:
  int cellIndex(float x, float y) const;  // -1 outside the grid

  GroundParameters parameters_;
  AxisBox region_;
  double inverse_cell_ = 0.0;  // 1 / cell_size
  int nx_ = 0;
  int ny_ = 0;
  std::vector<float> lowest_;        // per cell, rank smallest z, sorted ascending
  std::vector<std::uint8_t> count_;  // per cell, number of values held in lowest_ (<= rank)
  std::vector<float> ground_;        // per cell, envelope G
  std::vector<int> point_cells_;     // per point of the current call, its cell (-1 outside)
};

}  // namespace orchard_nav::perception
