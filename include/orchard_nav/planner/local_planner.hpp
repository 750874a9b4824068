// Smooth-Planner ("Smooth-Planner: a robust gradient-based local trajectory planning method for
// non-holonomic orchard robots"; docs/design.md section 4): one replanning cycle per plan() call.
//
//   0. Start check (extension): a robot closer than d_safe to an obstacle (e.g. after a tracking
//      error), or just outside it but heading towards it from rest, would otherwise stop for good,
//      every cycle refused. If d_start < d_safe + kEscapeTolerance and the robot is still outside
//      the footprint's circumscribed radius r (d_start > r + kEscapeTolerance: it cannot touch
//      the obstacle), it escapes: the cycle plans as usual (the first segments anchored on the
//      guiding path), but the dense post-check demands d >= min(d_safe, d_start -
//      kEscapeTolerance) (never closer than now) until the curve first reaches d_safe, and d_safe
//      from there on. Closer than r + kEscapeTolerance gives kStartInCollision.
//   1. Phi_0: uniform B-spline along the next `horizon` of the task path, first p control points
//      fixed by the robot state (leaves tangent to the heading), last p on the path.
//   2. Collision set: control points with d_obs < d_safe (k-d tree over the projected cloud).
//   3. Guiding path tau: A* on the OctoMap occupancy inflated by d_safe; one anchor per index.
//   4. J = lambda_s J_s + lambda_c J_c + lambda_k J_k (+ optional curvature extension).
//   5. L-BFGS from the previous solution shifted to now (hot start) or from Phi_0 with the
//      colliding points moved onto their anchors (cold start).
//   6. Dense post-check; up to max_retries re-runs of 2-5 with a stronger lambda_c; otherwise a
//      stopping trajectory with the reason - never a colliding trajectory.
// Not thread-safe: one planner per node, called from one thread.
#pragma once

#include <optional>

#include "orchard_nav/planner/front_end.hpp"
#include "orchard_nav/planner/obstacle_index.hpp"
#include "orchard_nav/planner/parameters.hpp"
#include "orchard_nav/planner/planning_types.hpp"
#include "orchard_nav/planner/uniform_bspline.hpp"

namespace orchard_nav::planner {

class LocalPlanner {
 public:
  /// Tolerance of the escape from a start inside d_safe [m] (step 0): the escaping curve may come
  /// this much closer than the start (the curve leaves along the heading, which may run parallel
  /// to the obstacle); it must exceed Parameters::check_min_step by the post-check's construction.
  static constexpr double kEscapeTolerance = 0.03;

  /// @throws std::invalid_argument if params.validate() fails.
  explicit LocalPlanner(const Parameters& params);

  /// One planning cycle. Never throws on bad input: an invalid request gives kInvalidInput with
  /// the reason.
  PlanningResult plan(const PlanningRequest& request);

  /// Forgets the previous solution, so the next cycle starts cold (e.g. after a new task path).
  void resetHotStart() { previous_.reset(); }

  const Parameters& parameters() const { return params_; }

 private:
  /// The previous cycle's solution in the planning frame, its t = 0 at start_time.
  struct PreviousSolution {
    UniformBSpline spline;
    double start_time;
  };

  PlanningResult planValidated(const PlanningRequest& request);

  Parameters params_;
  FrontEnd front_end_;
  ObstacleIndex obstacles_;
  std::optional<PreviousSolution> previous_;
};

/// Why a request is invalid, or nullopt when it is acceptable.
std::optional<std::string> validateRequest(const PlanningRequest& request,
                                           const Parameters& params);

}  // namespace orchard_nav::planner
