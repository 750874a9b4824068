// The front-end's occupancy: obstacle points of the local window are stored in an OctoMap
// (planar robot: every point is projected onto one z slice, so each occupied leaf is one planar
// cell of size `resolution`), and a dense configuration-space layer marks every cell whose
// centre is within `inflation_radius` of an occupied voxel centre as blocked - the way a Nav2
// inflation layer turns obstacles into robot-centre space. The OctoMap keys are taken relative to
// the window's lower corner, so odometry coordinates of any size stay inside OctoMap's key range.
//
// Guarantee: a point o of the cloud lies within resolution * sqrt(2) / 2 of its voxel centre, so
// a free cell centre c has true clearance ||c - o|| >= inflation_radius - resolution / sqrt(2).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

namespace orchard_nav::planner {

class InflatedOccupancy {
 public:
  InflatedOccupancy();
  ~InflatedOccupancy();
  InflatedOccupancy(const InflatedOccupancy&) = delete;
  InflatedOccupancy& operator=(const InflatedOccupancy&) = delete;

  /// Rebuilds the OctoMap and the inflated layer over the window [lo, hi].
  /// Points outside the window are ignored.
  /// @pre lo < hi component-wise, window at most 2000 m wide, resolution in [0.01, 10],
  ///      inflation_radius >= 0, all finite (throws std::invalid_argument otherwise).
  void build(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& lo,
             const Eigen::Vector2d& hi, double resolution, double inflation_radius);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  /// Number of occupied leaves in the OctoMap (one per occupied planar cell).
  std::size_t occupiedVoxels() const;

  bool inside(const Eigen::Vector2i& cell) const {
    return cell.x() >= 0 && cell.y() >= 0 && cell.x() < width_ && cell.y() < height_;
  }
  /// Cells outside the window are blocked.
  bool blocked(const Eigen::Vector2i& cell) const {
    return !inside(cell) || blocked_[static_cast<std::size_t>(cell.y()) * width_ + cell.x()] != 0;
  }
  Eigen::Vector2i cellOf(const Eigen::Vector2d& p) const;
  Eigen::Vector2d centreOf(const Eigen::Vector2i& cell) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double resolution_ = 0.1;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> blocked_;
  std::vector<std::uint8_t> seen_;
};

}  // namespace orchard_nav::planner
