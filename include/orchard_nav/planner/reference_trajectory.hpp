// The initial trajectory Phi_0 (docs/design.md section 4, step 1): the next `horizon` metres of the
// task path from the robot's projection onto it, timed by the path's speed profile, fitted by a
// uniform B-spline whose first p control points are fixed by the robot state (position, heading,
// speed) and last p by the state at the horizon end (on the path, along its tangent, v = 0 at the
// path's end).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "orchard_nav/planner/bspline_fit.hpp"
#include "orchard_nav/planner/parameters.hpp"
#include "orchard_nav/planner/planning_types.hpp"

namespace orchard_nav::planner {

/// The part of the task path that is planned over, in a frame translated by `origin`.
struct PathWindow {
  std::vector<Eigen::Vector2d> points;  ///< from the robot's projection, >= 2 points
  std::vector<double> speeds;           ///< one per point, clamped [m/s]
  std::vector<double> arc_length;       ///< cumulative, arc_length.front() = 0
  bool reaches_path_end = false;        ///< the path ends inside the horizon
  double remaining_length = 0.0;        ///< from the projection to the path's end [m]
};

/// Extracts the next `horizon` metres after the closest point of the path to `from` (planning
/// frame; the robot's position when not given, e.g. the plan's start state when that is the
/// previous plan's, LocalPlanner step 1).
/// @pre request.path has >= 2 finite points (validated by the caller).
PathWindow extractPathWindow(const PlanningRequest& request, const Parameters& params,
                             const Eigen::Vector2d& origin,
                             const std::optional<Eigen::Vector2d>& from = std::nullopt);

struct ReferenceTrajectory {
  UniformBSpline spline;
  BoundaryState start;
  BoundaryState end;
  std::vector<FitTarget> targets;  ///< the timed path samples it was fitted to
};

/// Phi_0 over `window`, ending at the farthest arc length whose p end control points all satisfy
/// `is_free` (trying the full window, then backing off in steps of 0.5 m); nullopt when no end
/// is free within the window. `start` is the robot state in the window's frame.
std::optional<ReferenceTrajectory> buildReference(
    const PathWindow& window, const BoundaryState& start, const Parameters& params,
    const std::function<bool(const Eigen::Vector2d&)>& is_free);

}  // namespace orchard_nav::planner
