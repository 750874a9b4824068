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
//      fixed by the robot state (leaves tangent to the heading), last p on the path. Extension
//      (start_on_previous_plan): while the robot is within plan_start_max_deviation of the
//      previous plan at now, the start state is the previous plan's there instead.
//   2. Collision set: control points with d_obs < d_safe (k-d tree over the fused map's points).
//   3. Guiding path tau: A* on the fused map's occupancy inflated by d_safe; one anchor per index.
//   4. J = lambda_s J_s + lambda_c J_c + lambda_k J_k (+ optional curvature extension).
//   5. L-BFGS from the previous solution shifted to now (hot start) or from Phi_0 with the
//      colliding points moved onto their anchors (cold start).
//   6. Dense post-check; up to max_retries re-runs of 2-5 with a stronger lambda_c; otherwise a
//      stopping trajectory with the reason - never a colliding trajectory.
// Obstacles: a rolling OctoMap fused over clouds (FusedObstacleMap), updated once per cloud by
// updateMap(), which also rebuilds the k-d tree and the A* occupancy; every plan() until the next
// cloud only queries them. The optimiser sees only control points and anchors.
// Not thread-safe: one planner per node, called from one thread.
#pragma once

#include <optional>

#include "orchard_nav/planner/front_end.hpp"
#include "orchard_nav/planner/fused_obstacle_map.hpp"
#include "orchard_nav/planner/obstacle_index.hpp"
#include "orchard_nav/planner/parameters.hpp"
#include "orchard_nav/planner/planning_types.hpp"
#include "orchard_nav/planner/replan_steps.hpp"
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

  /// Fuses one obstacle cloud (planning frame) seen from `sensor_origin` (the sensor at the
  /// cloud's stamp, e.g. Parameters::sensorOrigin of the robot pose then) into the map and
  /// rebuilds what the replans query. Returns false, leaving the map unchanged, for a cloud
  /// larger than max_obstacle_points or a non-finite origin (non-finite points are skipped).
  bool updateMap(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& sensor_origin);
  /// Forgets the fused map.
  void clearMap();
  const FusedObstacleMap& map() const { return map_; }

  /// One planning cycle against the fused map, plus the request's own obstacle points if it
  /// has any (for this cycle only, not fused). Never throws on bad input: an invalid request
  /// gives kInvalidInput with the reason.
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

  /// Steps 0-6 (replan_steps.hpp) on a validated request.
  PlanningResult planValidated(const PlanningRequest& request);
  /// The previous solution at request.time while the robot follows it (it passes within
  /// max_deviation of the robot now), else nullopt.
  std::optional<replan::PreviousAtNow> previousAtNow(const PlanningRequest& request,
                                                     const Eigen::Vector2d& origin,
                                                     double max_deviation) const;
  /// The previous solution at its point closest to the robot (replan::closestTime, within 2 s
  /// of now), for start_on_previous_plan; nullopt without one that still runs now.
  std::optional<replan::PreviousAtNow> previousAtRobot(const PlanningRequest& request,
                                                       const Eigen::Vector2d& origin) const;
  /// Success or braking ahead: `result` with the samples and the trajectory of q (cycle frame),
  /// which becomes the previous solution.
  PlanningResult accept(PlanningResult result, const Eigen::Matrix2Xd& q,
                        const PlanningRequest& request, std::vector<TrajectorySample> samples);

  /// The obstacles of this cycle: the map's index, or (request with its own points) an index
  /// over the map's and the request's points, built for this cycle.
  ObstacleIndex& cycleObstacles(const PlanningRequest& request, const Eigen::Vector2d& origin,
                                const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);

  Parameters params_;
  FrontEnd front_end_;
  FusedObstacleMap map_;
  ObstacleIndex map_obstacles_;
  ObstacleIndex request_obstacles_;
  /// Whether the front end holds the map's points (else the last request's).
  bool front_end_on_map_ = false;
  std::optional<PreviousSolution> previous_;
};

/// Why a request is invalid, or nullopt when it is acceptable.
std::optional<std::string> validateRequest(const PlanningRequest& request,
                                           const Parameters& params);

}  // namespace orchard_nav::planner
