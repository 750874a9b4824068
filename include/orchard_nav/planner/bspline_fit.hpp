// Boundary conditions and least-squares fitting of uniform B-splines.
//
// At t = 0 the value and the first p - 1 derivatives of a degree-p uniform B-spline depend only
// on Q_0..Q_{p-1}; at t = duration only on Q_{N-p}..Q_{N-1}. Fixing those p control points from
// a boundary state (position, velocity, acceleration; higher derivatives zero) therefore fixes
// the state exactly, which is how the planner makes the trajectory leave tangent to the robot's
// heading at the robot's speed.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "orchard_nav/planner/uniform_bspline.hpp"

namespace orchard_nav::planner {

/// A boundary state of the curve: p, p', p'' (p'' is ignored for degree 2).
struct BoundaryState {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();
};

/// The p control points Q_0..Q_{p-1} (as columns) giving state `s` at t = 0.
/// @pre 2 <= degree <= 7, dt > 0.
Eigen::Matrix2Xd startControlPoints(const BoundaryState& s, int degree, double dt);

/// d Q_k / d a for k = 0..p-1: how the start control points move with the start acceleration a
/// (position and velocity held). For the cubic: dt^2 (1/3, -1/6, 1/3). Empty for degree 2, whose
/// start state has no acceleration. @pre 2 <= degree <= 7, dt > 0.
Eigen::VectorXd startAccelerationWeights(int degree, double dt);

/// The p control points Q_{N-p}..Q_{N-1} giving state `s` at t = duration.
Eigen::Matrix2Xd endControlPoints(const BoundaryState& s, int degree, double dt);

/// A point the fitted curve should pass near at time t.
struct FitTarget {
  double t = 0.0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
};

/// Least-squares fit min sum_k ||p(t_k) - y_k||^2 + w_r sum ||Q_{i+1} - 2 Q_i + Q_{i-1}||^2 over
/// the free control points, with the first p fixed by `start` and, if given, the last p fixed by
/// `end`. The small regulariser (w_r = 1e-6) only makes the problem well posed where targets
/// are sparse.
/// The normal matrix depends only on the target times (and N, p, dt, the fixed ends): each thread
/// keeps the inverse of its last two and reuses it for a fit with the same times (to 1e-12 s),
/// as the reference and the hot start repeat cycle after cycle; the result is the same.
/// @pre num_control_points >= degree + 1 (>= 2 degree with `end`), targets finite, t_k inside
///      [0, (N - p) dt]. Violations throw std::invalid_argument.
UniformBSpline fitUniformBSpline(const std::vector<FitTarget>& targets, int num_control_points,
                                 int degree, double dt, const BoundaryState& start,
                                 const std::optional<BoundaryState>& end);

}  // namespace orchard_nav::planner
