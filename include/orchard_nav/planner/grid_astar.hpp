// A* (Hart et al. 1968) on the inflated occupancy: 8-connected moves of cost 1 and sqrt(2) cells,
// octile-distance heuristic (admissible and consistent, so the first path found is shortest on the
// grid). The grid path is then shortened by line-of-sight shortcuts checked against the same
// inflated grid, giving the guiding path tau as a polyline from `start` to `goal`.
//
// Optional two-tier mode (hard_clearance below the grid's inflation radius, like Nav2's lethal /
// inscribed / inflated costs): cells whose clearance c lies in [hard, inflation) are passable at
// a cost that grows linearly with the intrusion, step * (1 + kMarginPenalty * (inflation - c) /
// (inflation - hard)), so the path keeps the full margin where the free space allows and uses
// the margin - as far from both sides as possible - only in a gap narrower than that.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "orchard_nav/planner/inflated_occupancy.hpp"

namespace orchard_nav::planner {

class GridAStar {
 public:
  /// Shortest collision-free path from start to goal, or nullopt when none exists in the window.
  /// The start and goal cells are treated as free (their control points were found free by the
  /// exact k-d tree check, which the conservative inflated grid may disagree with).
  /// `preferred_side` (+1 left of start->goal, -1 right, 0 none) makes moves into cells on the
  /// other side 50 % dearer: hysteresis so that a symmetric obstacle is passed on the same side
  /// from one cycle to the next (costs only grow, so the heuristic stays admissible).
  /// `hard_clearance` (default: the grid's inflation radius, i.e. only free cells) enables the
  /// two-tier mode above. Cells below it are impassable, except that the search never demands
  /// more than its own endpoints have: the effective bound is min(hard, c(start), c(goal)), so a
  /// start that lies inside the margin (a robot that got close to an obstacle) still escapes.
  /// Shortcuts never pass closer to an obstacle than the grid cells they replace.
  /// @pre start and goal finite; cells outside the grid give nullopt.
  std::optional<std::vector<Eigen::Vector2d>> search(const InflatedOccupancy& grid,
                                                     const Eigen::Vector2d& start,
                                                     const Eigen::Vector2d& goal,
                                                     int preferred_side = 0,
                                                     double hard_clearance = INFINITY);

  /// Extra cost factor per unit of relative intrusion into the margin (two-tier mode): a step
  /// through a cell at the hard bound costs 1 + kMarginPenalty times a free step.
  static constexpr float kMarginPenalty = 4.0f;

  /// Side of a path relative to the chord from its first to its last point: the sign of the cross
  /// product at the point farthest from the chord (0 for a straight path).
  static int sideOf(const std::vector<Eigen::Vector2d>& path);

  /// Whether every segment of `path` keeps clearance >= bound on the grid, the cells of its first
  /// and last points excepted (as in search(): they are the caller's control points).
  static bool polylineClear(const InflatedOccupancy& grid, const std::vector<Eigen::Vector2d>& path,
                            double bound);

  /// The least clearance of the cells along `path` (sampled as polylineClear() does, the cells
  /// of its first and last points excepted), capped at the grid's inflation radius; the
  /// inflation radius for a path without such cells. @pre path.size() >= 2.
  static double polylineClearance(const InflatedOccupancy& grid,
                                  const std::vector<Eigen::Vector2d>& path);

  /// Nodes expanded by the last search.
  int lastExpansions() const { return expansions_; }

 private:
  /// Whether every cell along a-b (except the start and goal cells) has clearance >= bound.
  static bool lineFree(const InflatedOccupancy& grid, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b, const Eigen::Vector2i& start_cell,
                       const Eigen::Vector2i& goal_cell, double bound);

  /// Per cell: cost so far, parent, closed flag, valid only where stamp_ equals search_: a search
  /// touches a few hundred cells of a grid of tens of thousands, so it starts a new generation
  /// instead of resetting the whole grid.
  std::vector<float> g_;
  std::vector<int> parent_;
  std::vector<std::uint8_t> closed_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t search_ = 0;
  int expansions_ = 0;
};

}  // namespace orchard_nav::planner
