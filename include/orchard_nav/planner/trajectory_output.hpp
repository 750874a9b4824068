// Turning a B-spline into the timed samples published as /local_plan, and the stopping
// trajectory published when no collision-free trajectory exists.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "orchard_nav/geometry/pose2d.hpp"
#include "orchard_nav/planner/planning_types.hpp"
#include "orchard_nav/planner/uniform_bspline.hpp"

namespace orchard_nav::planner {

/// Samples at arc-length `spacing` (plus the end): position + origin, theta = atan2 of p'(t)
/// (the previous heading, starting from initial_heading, where the speed is below 1e-6 m/s),
/// t = start_time + curve time, v = ||p'(t)||. @pre spacing > 0.
std::vector<TrajectorySample> sampleTrajectory(const UniformBSpline& curve,
                                               const Eigen::Vector2d& origin, double start_time,
                                               double spacing, double initial_heading);

/// The samples up to arc length `stop_distance` (measured along them from the first), re-timed so
/// that the speed brakes to 0 there at `deceleration`: v'_k = min(v_k, sqrt(2 a (s_stop - s_k))),
/// t'_k = t_0 + sum of ds / max(mean v', 0.01 m/s) (a floored mean speed per step keeps the last
/// step finite). The last sample lies at stop_distance with v = 0.
/// @pre samples not empty, stop_distance >= 0, deceleration > 0 (throws std::invalid_argument).
std::vector<TrajectorySample> brakeToStopAt(const std::vector<TrajectorySample>& samples,
                                            double stop_distance, double deceleration);

/// Braking along the current heading at constant `deceleration` from `speed` to rest, sampled at
/// `spacing`: s_k = k spacing, v_k = sqrt(v0^2 - 2 a s_k), t_k = (v0 - v_k) / a; a single sample
/// at the pose with v = 0 when the robot stands still. @pre deceleration, spacing > 0.
std::vector<TrajectorySample> stoppingTrajectory(const Pose2D& pose, double speed,
                                                 double deceleration, double spacing,
                                                 double start_time);

}  // namespace orchard_nav::planner
