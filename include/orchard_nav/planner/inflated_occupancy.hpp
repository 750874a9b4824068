// The front-end's occupancy: the obstacle points of the window (the fused OctoMap's occupied
// cells, FusedObstacleMap) and a dense configuration-space layer holding, per cell, the exact
// distance from the cell centre to the nearest of those points (the way a Nav2 inflation layer
// turns obstacles into robot-centre space). A cell is blocked when that clearance is below
// `inflation_radius`. Built once per map update (LocalPlanner::updateMap) and read by every
// replan until the next, through a query offset (the replans work in a robot-centred frame).
//
// Why exact point distances and not discs around voxel centres: a voxel centre is up to
// resolution * sqrt(2) / 2 (7 cm at 0.1 m) from the points it stands for, so disc inflation
// blocks cells whose true clearance is up to 7 cm above the radius. In a 1.65 m gap between a
// bin and a trunk (at most 0.825 m from both) that closed the only passage at 0.825 m inflation.
//
// Guarantee: a free cell centre c has true clearance ||c - o|| >= inflation_radius for every
// cloud point o, and clearance() is exact below inflation_radius.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace orchard_nav::planner {

class InflatedOccupancy {
 public:
  /// Rebuilds the clearance layer over the window [lo, hi]; points up to inflation_radius
  /// outside it still reach the clearance of the cells inside. Cost O(points log points) here;
  /// clearance() is computed per cell on first use. Resets the query offset to zero.
  /// @pre lo < hi component-wise, window at most 2000 m wide, resolution in [0.01, 10],
  ///      inflation_radius >= 0, all finite (throws std::invalid_argument otherwise).
  void build(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& lo,
             const Eigen::Vector2d& hi, double resolution, double inflation_radius);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  /// Number of cells of the window holding at least one point.
  std::size_t occupiedCells() const { return occupied_cells_; }
  /// Positions given to cellOf() and returned by centreOf() are in a frame translated by
  /// `offset` from the frame of build()'s points (as ObstacleIndex::setQueryOffset).
  void setQueryOffset(const Eigen::Vector2d& offset) { offset_ = offset; }

  bool inside(const Eigen::Vector2i& cell) const {
    return cell.x() >= 0 && cell.y() >= 0 && cell.x() < width_ && cell.y() < height_;
  }
  /// Cells outside the window are blocked.
  bool blocked(const Eigen::Vector2i& cell) const { return clearance(cell) < inflation_radius_; }
  /// Distance [m] from the cell centre to the nearest cloud point: exact when below
  /// inflationRadius(), +infinity when at or above it (not computed there); 0 outside the window.
  /// Computed on first use of each cell and cached: A* reads only the cells it expands, so a
  /// cycle costs O(expanded cells), not O(points x cells of an inflation disc).
  double clearance(const Eigen::Vector2i& cell) const;
  double inflationRadius() const { return inflation_radius_; }
  Eigen::Vector2i cellOf(const Eigen::Vector2d& p) const;
  Eigen::Vector2d centreOf(const Eigen::Vector2i& cell) const;

 private:
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d offset_ = Eigen::Vector2d::Zero();
  std::size_t occupied_cells_ = 0;
  double resolution_ = 0.1;
  int width_ = 0;
  int height_ = 0;
  double inflation_radius_ = 0.0;
  /// Cache of clearance() per cell; NaN = not computed yet.
  mutable std::vector<double> clearance_;
  std::vector<std::uint8_t> seen_;
  /// The cloud's distinct planar points bucketed on a grid of inflation_radius cells (CSR:
  /// bucket b holds bucket_points_[bucket_start_[b] .. bucket_start_[b + 1])), so a clearance
  /// below the radius is found among the 3 x 3 buckets around a cell centre.
  Eigen::Vector2d bucket_origin_ = Eigen::Vector2d::Zero();
  double bucket_size_ = 1.0;
  int bucket_width_ = 0;
  int bucket_height_ = 0;
  std::vector<int> bucket_start_;
  std::vector<Eigen::Vector2d> bucket_points_;
};

}  // namespace orchard_nav::planner
