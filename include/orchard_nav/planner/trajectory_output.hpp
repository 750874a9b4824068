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

/// Braking along the current heading at constant `deceleration` from `speed` to rest, sampled at
/// `spacing`: s_k = k spacing, v_k = sqrt(v0^2 - 2 a s_k), t_k = (v0 - v_k) / a; a single sample
/// at the pose with v = 0 when the robot stands still. @pre deceleration, spacing > 0.
std::vector<TrajectorySample> stoppingTrajectory(const Pose2D& pose, double speed,
                                                 double deceleration, double spacing,
                                                 double start_time);

}  // namespace orchard_nav::planner
