// Collision-free initial trajectory generator ("Smooth-Planner: a robust gradient-based local
// trajectory planning method for non-holonomic orchard robots", "front-end"): collision set,
// guiding path tau by A* on the inflated OctoMap occupancy, and one anchor p_i on tau per colliding
// index.
//
// For each run of consecutive colliding control points (d_obs(Q_i) < d_safe + margin: the
// optimiser gets a clearance buffer over the post-check's d_safe) A* searches from the last free
// control point before the run to the first free one after it (stepping further out while those
// sit in inflated cells), on the occupancy inflated by d_safe + margin in two-tier mode: cells
// between d_safe and d_safe + margin are passable at a cost (GridAStar), so a gap that leaves less
// than the margin is still found, through its middle. The colliding Q_i of the run, i in (a, b),
// get the anchors p_i = tau((i - a) / (b - a) * length(tau)): distinct, ordered like the indices
// and spaced like the uniform knots.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "orchard_nav/planner/cost_terms.hpp"
#include "orchard_nav/planner/grid_astar.hpp"
#include "orchard_nav/planner/inflated_occupancy.hpp"
#include "orchard_nav/planner/obstacle_index.hpp"

namespace orchard_nav::planner {

/// Why the front-end found no usable collision set.
enum class FrontEndFailure {
  kNone,         ///< feasible
  kNoGuidePath,  ///< A* found no path around a colliding run (e.g. row blocked)
};

struct FrontEndResult {
  /// False when some colliding run has no guiding path.
  bool feasible = true;
  FrontEndFailure failure = FrontEndFailure::kNone;
  /// Why it is infeasible (empty when feasible).
  std::string reason;
  /// New anchors (indices not yet anchored), sorted by index.
  std::vector<CollisionAnchor> anchors;
  /// Guiding paths found, one polyline per (merged) colliding run, from Q_a to Q_b ...
  std::vector<std::vector<Eigen::Vector2d>> guide_paths;
  /// ... and the (a, b) index pair of each.
  std::vector<std::pair<int, int>> runs;
  /// Number of A* searches and nodes they expanded, and of runs that kept the previous cycle's
  /// guiding path instead (no search).
  int searches = 0;
  int expansions = 0;
  int reused_guides = 0;
};

class FrontEnd {
 public:
  /// A previous detour serves a run whose midpoint lies within this distance of its own [m].
  static constexpr double kReuseDistance = 2.0;

  /// @pre safe_distance > 0, resolution in [0.01, 10], clearance_margin >= 0.
  ///      The collision set and the occupancy's inflation use safe_distance + clearance_margin;
  ///      A* never goes below safe_distance (Parameters::clearance_margin).
  /// @param two_tier  A* may enter the margin at a cost where a gap is narrower (else the whole
  ///        inflation is a hard bound; Parameters::astar_two_tier).
  /// @param side_hysteresis  A* prefers the previous cycle's detour side near the same place, and
  ///        a run keeps that detour's guide while it holds (run();
  ///        Parameters::astar_side_hysteresis).
  FrontEnd(double safe_distance, double resolution, double clearance_margin, bool two_tier = true,
           bool side_hysteresis = true);

  /// Sets the obstacles and the window (planning frame; the caller keeps `points` alive and
  /// unchanged until the next call). The occupancy is built lazily, only when a collision run
  /// needs A*, and then serves every cycle until the next call (once per map update).
  void setObstacles(const std::vector<Eigen::Vector2d>* points, const Eigen::Vector2d& lo,
                    const Eigen::Vector2d& hi);
  /// Starts a cycle working in a frame translated by `origin` from the planning frame (the
  /// control points given to run(), the A* paths and the anchors are in that frame). The detours
  /// found in the previous cycle are kept: their sides as A* preferences (hysteresis), their
  /// guiding paths for reuse (run()).
  void beginCycle(const Eigen::Vector2d& origin = Eigen::Vector2d::Zero());
  /// Collision set and anchors for control points q. A run whose previous-cycle detour (midpoint
  /// within kReuseDistance) still holds keeps it instead of a new A* search (EGO-Planner likewise
  /// searches only when the trajectory collides): the guide is Q_a, the previous guide's vertices
  /// that project strictly between Q_a and Q_b, Q_b, accepted when it has a vertex besides Q_a
  /// and Q_b and every segment keeps, on the current occupancy, the clearance the previous guide
  /// had when A* found it (d_safe + margin, or less where two-tier A* entered the margin: the
  /// guide is as good as it was, so a search would not find a better one unless the map
  /// changed around it); else A* runs as usual.
  /// @param fixed_front, fixed_back  numbers of fixed points at each end; they cannot move, so they
  ///        are never part of the collision set (the dense post-check judges the curve itself).
  /// @param anchored  per index, whether it already has an anchor (retries); may be empty.
  /// @param forced    per index, whether to treat it as colliding although d_obs >= d_safe
  ///        (retries: the control points supporting a curve segment that still collides);
  ///        may be empty.
  FrontEndResult run(const Eigen::Matrix2Xd& q, int fixed_front, int fixed_back,
                     const ObstacleIndex& obstacles, const std::vector<bool>& anchored,
                     const std::vector<bool>& forced = {});

  /// The occupancy of the current obstacles, queried in this cycle's frame (built on first use).
  const InflatedOccupancy& occupancy();
  bool occupancyBuilt() const { return built_; }

 private:
  double safe_distance_;
  double resolution_;
  double clearance_margin_;
  bool two_tier_;
  bool side_hysteresis_;
  const std::vector<Eigen::Vector2d>* points_ = nullptr;
  Eigen::Vector2d lo_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d hi_ = Eigen::Vector2d::Ones();
  bool built_ = false;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  /// A detour found in a cycle, in the planning frame: midpoint of its run, side, guiding path,
  /// and the least clearance along that path when it was found (capped at the inflation).
  struct Detour {
    Eigen::Vector2d midpoint;
    int side;
    std::vector<Eigen::Vector2d> path;
    double clearance;
  };
  /// The previous cycle's guide for the run from a to b (cycle frame) if it still holds.
  std::optional<std::vector<Eigen::Vector2d>> reusableGuide(const InflatedOccupancy& grid,
                                                            const Eigen::Vector2d& a,
                                                            const Eigen::Vector2d& b,
                                                            const Eigen::Vector2d& midpoint) const;

  std::vector<Detour> previous_detours_, current_detours_;
  InflatedOccupancy occupancy_;
  GridAStar astar_;
};

/// The point at arc length fraction `fraction` in [0, 1] along a polyline. @pre non-empty.
Eigen::Vector2d pointAlongPolyline(const std::vector<Eigen::Vector2d>& polyline, double fraction);

}  // namespace orchard_nav::planner
