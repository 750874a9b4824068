// Dense post-check of a trajectory against the obstacle cloud (docs/design.md section 4, step 6).
//
// Sphere tracing in time: at p(t) the nearest obstacle is d away, so every point within d - d_safe
// of p(t) is at least d_safe from all obstacles. The curve moves at most v_bound * h in time h
// (v_bound = max ||V_i||, convex hull of the derivative), so the next check is at
// t + (d - d_safe) / v_bound. A point with d < d_safe + min_step counts as a collision, so every
// step is at least min_step long and every point of the continuous curve that passes the check is
// at least d_safe from every obstacle point (conservative by min_step).
#pragma once

#include <optional>

#include "orchard_nav/planner/obstacle_index.hpp"
#include "orchard_nav/planner/uniform_bspline.hpp"

namespace orchard_nav::planner {

/// First time found at which the curve comes closer than safe_distance + min_step to an obstacle,
/// or nullopt if the whole curve keeps >= safe_distance.
///
/// Escape mode (escape_distance < safe_distance, a start inside or just outside d_safe): the bound
/// is escape_distance from t = 0 until the first check point with
/// d >= max(safe_distance, d(0)) + min_step (out of d_safe and farther than the start), and
/// safe_distance from there on, so the curve may stay as close as escape_distance while it gets
/// out but must keep safe_distance once it is out. Each step is sized with the bound in force, so
/// the guarantee holds for the continuous curve as above.
/// @pre safe_distance >= 0, min_step > 0, 0 <= escape_distance <= safe_distance (default: equal,
///      the plain check).
std::optional<double> firstCollisionTime(const UniformBSpline& curve,
                                         const ObstacleIndex& obstacles, double safe_distance,
                                         double min_step, double escape_distance = -1.0);

}  // namespace orchard_nav::planner
