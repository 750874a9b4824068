// Hot start ("Smooth-Planner: a robust gradient-based local trajectory planning method for
// non-holonomic orchard robots": "utilising the solution from the previous control cycle as the
// initial guess"): the previous trajectory, shifted to the current time and re-expressed on the
// current cycle's knots with the current boundary states.
#pragma once

#include <Eigen/Core>

#include "orchard_nav/planner/reference_trajectory.hpp"
#include "orchard_nav/planner/uniform_bspline.hpp"

namespace orchard_nav::planner {

/// Least-squares fit, with the reference's control-point count and boundary states, to
/// previous(elapsed + tau) - offset on the overlap tau in [0, previous.duration() - elapsed]
/// and to the reference itself after it (samples every knot_interval / 4).
/// @pre 0 <= elapsed < previous.duration(); offset finite.
UniformBSpline shiftPreviousSolution(const UniformBSpline& previous, double elapsed,
                                     const Eigen::Vector2d& offset,
                                     const ReferenceTrajectory& reference);

}  // namespace orchard_nav::planner
