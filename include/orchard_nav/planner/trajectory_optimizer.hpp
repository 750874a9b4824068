// L-BFGS (Liu & Nocedal 1989, LBFGS++ with a strong-Wolfe backtracking line search) over the
// free control points: x = flattened Q_i for fixed_front <= i < N - fixed_back (eq. 10 of
// "Smooth-Planner: a robust gradient-based local trajectory planning method for non-holonomic
// orchard robots"),
// optionally preceded by a change da of the start acceleration: the first control points then
// move as Q_k = Q_k + w_k da (w from startAccelerationWeights), which keeps the start position,
// heading and speed fixed but lets the start curvature be chosen (a unicycle commands its turn
// rate directly; pinning the curvature to 0 every cycle would keep the robot from ever turning).
#pragma once

#include <Eigen/Core>

#include "orchard_nav/planner/cost_terms.hpp"

namespace orchard_nav::planner {

struct OptimizerSettings {
  int max_iterations = 200;               ///< iteration cap, >= 1
  double gradient_tolerance = 1e-5;       ///< stop when ||g|| <= tol * max(1, ||x||)
  double relative_cost_tolerance = 1e-6;  ///< stop when J fell by less than this fraction in 3 its
  double time_budget = 0.02;              ///< wall-time cap [s], > 0
  /// w_k of the start acceleration; empty keeps the first fixed_front points fixed. Otherwise its
  /// size must be fixed_front.
  Eigen::VectorXd start_acceleration_weights;
};

struct OptimizerReport {
  /// L-BFGS iterations. When the time cap or a line-search failure ends the solve LBFGS++ gives no
  /// count; it is then the number of evaluations (an upper bound).
  int iterations = 0;
  int evaluations = 0;  ///< cost + gradient evaluations
  double initial_cost = 0.0;
  double final_cost = 0.0;
  bool hit_time_cap = false;
  bool line_search_failed = false;
};

/// Minimises cost over the free columns of q in place; q ends at the best point evaluated.
/// @pre fixed_front + fixed_back < q.cols(), q finite, settings valid (throws otherwise).
OptimizerReport optimizeControlPoints(const TrajectoryCost& cost, Eigen::Matrix2Xd& q,
                                      int fixed_front, int fixed_back,
                                      const OptimizerSettings& settings);

}  // namespace orchard_nav::planner
