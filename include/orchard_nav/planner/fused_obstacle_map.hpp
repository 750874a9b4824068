// The planner's memory of obstacles: a rolling planar OctoMap around the robot, fused over
// clouds with log-odds (hits, misses, clamping: OctoMap's own occupancy model), which the A*
// occupancy, the collision set and the dense post-check all read (LocalPlanner::updateMap), so a
// plan never cuts an obstacle the sensor saw before but does not see now (a box beside the
// robot, a trunk behind another).
//
// Planar map: every cell is one leaf of a single z slice of the OcTree (the planner plans in the
// plane). Per occupied cell the map also keeps the cloud's own planar points (deduplicated on a
// `point_spacing` sub-grid) and the height range of its hits, so clearances stay exact to
// point_spacing * sqrt(2) / 2 instead of the cell's half diagonal.
//
// One integrate() per cloud:
//   hits   every cell holding a point of the cloud: log-odds += log(p_hit / (1 - p_hit)).
//   misses every occupied cell of the map NOT hit by this cloud that some ray of this cloud passed
//          through: log-odds += log(p_miss / (1 - p_miss)). A ray is the segment from the sensor
//          origin to one obstacle point; it passes through a cell when, in the plane, its
//          bearing lies within the cell's angular extent seen from the sensor and it ends beyond
//          the cell's farthest corner (exact for a square cell: the rays from a point that meet
//          a convex cell are those within its angular extent), and when its height above that
//          cell lies within the cell's hit height range +- miss_height_tolerance (a ray passing
//          above a low box proves nothing about the box).
//   window cells farther than window_radius (per axis) from the sensor are forgotten.
//   Clamping at [clamp_min, clamp_max]; a cell below 0.5 leaves the occupied set (its free leaf
//   stays, against flicker, until the tree is compacted).
//
// Why misses only on occupied cells, and only along rays to obstacle points (the cheaper
// free-space model): the planner reads only occupied cells, so marking free space that holds no
// obstacle changes no plan; walking every ray cell by cell would cost ~100 cells per point
// (13k points: > 1 M updates) where this costs a few bins per occupied cell. Rays to ground
// returns are not available (perception removes the ground), so a cell is cleared only when the
// sensor saw something behind it through it: a conservative choice (an obstacle is forgotten only
// on evidence), which in an orchard row (trunks and canopy behind nearly everything) still clears.
//
// Clearing: with the defaults (p_hit 0.7, p_miss 0.4, clamp_max 0.9) a return seen once is gone
// after 3 clouds that see through it (0.847 - 3 x 0.405 < 0), and a cell seen many times
// (clamped at 0.9, log-odds 2.197) after 6: a moving obstacle leaves no cell behind it for more
// than 6 clouds in which the place is seen through.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <vector>

namespace orchard_nav::planner {

struct FusedMapSettings {
  double resolution = 0.10;            ///< cell size [m], [0.02, 1]
  double window_radius = 12.0;         ///< half side of the square window kept [m], [1, 1000]
  double prob_hit = 0.7;               ///< P(occupied | hit), (0.5, 1)
  double prob_miss = 0.4;              ///< P(occupied | ray through), (0, 0.5)
  double clamp_min = 0.12;             ///< lower clamp of the occupancy probability, (0, 0.5)
  double clamp_max = 0.9;              ///< upper clamp, (0.5, 1)
  double point_spacing = 0.01;         ///< sub-grid of the kept points [m], (0, resolution]
  double miss_height_tolerance = 0.1;  ///< [m], >= 0

  /// Throws std::invalid_argument naming the first setting out of range.
  void validate() const;
};

class FusedObstacleMap {
 public:
  /// @throws std::invalid_argument if settings.validate() fails.
  explicit FusedObstacleMap(const FusedMapSettings& settings);
  ~FusedObstacleMap();
  FusedObstacleMap(const FusedObstacleMap&) = delete;
  FusedObstacleMap& operator=(const FusedObstacleMap&) = delete;

  /// Fuses one cloud (obstacle points in the planning frame, z above the ground plane) seen from
  /// `sensor` (the sensor origin at the cloud's stamp, same frame), and moves the window to it.
  /// Non-finite points are skipped; points outside the window or OctoMap's key range ignored.
  /// @pre sensor finite (throws std::invalid_argument).
  void integrate(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& sensor);

  /// Forgets everything.
  void clear();

  /// The planar points of every occupied cell (planning frame), rebuilt by integrate().
  const std::vector<Eigen::Vector2d>& occupiedPoints() const { return points_; }
  /// Number of occupied cells (OctoMap leaves above 0.5).
  std::size_t occupiedCells() const;
  /// Occupancy probability of the cell containing p, or 0 when the map holds no such cell.
  double occupancy(const Eigen::Vector2d& p) const;
  /// Lower and upper corner of the current window (planning frame).
  Eigen::Vector2d windowLow() const { return centre_.array() - settings_.window_radius; }
  Eigen::Vector2d windowHigh() const { return centre_.array() + settings_.window_radius; }
  const FusedMapSettings& settings() const { return settings_; }

 private:
  /// Re-keys the map relative to a new anchor near `near` (see kReanchorDistance).
  void reanchor(const Eigen::Vector2d& near);

  struct Impl;
  FusedMapSettings settings_;
  std::unique_ptr<Impl> impl_;
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d anchor_ = Eigen::Vector2d::Zero();
  bool anchored_ = false;
  std::vector<Eigen::Vector2d> points_;
};

}  // namespace orchard_nav::planner
