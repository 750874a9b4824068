// The steps of one LocalPlanner cycle (local_planner.hpp, steps 0-6), each a function of plain
// inputs so that it can be tested alone. Every position is in the cycle's frame, translated by the
// robot position from the planning frame; the obstacles are queried in that frame
// (ObstacleIndex::setQueryOffset).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "orchard_nav/planner/bspline_fit.hpp"
#include "orchard_nav/planner/cost_terms.hpp"
#include "orchard_nav/planner/front_end.hpp"
#include "orchard_nav/planner/obstacle_index.hpp"
#include "orchard_nav/planner/parameters.hpp"
#include "orchard_nav/planner/planning_types.hpp"
#include "orchard_nav/planner/uniform_bspline.hpp"

namespace orchard_nav::planner::replan {

/// Step 0: how close the start is. A start within d_safe + tolerance but farther than the
/// circumscribed radius r + tolerance escapes: the plan keeps min(d_safe, d_start - tolerance)
/// until it is out of d_safe (tolerance = max(escape_tolerance, 2 check_min_step)).
struct StartCheck {
  double distance = 0.0;      ///< d_start, nearest obstacle from the robot [m]
  double clearance = 0.0;     ///< the clearance the plan must keep until out of d_safe [m]
  bool escaping = false;      ///< clearance < d_safe
  bool in_collision = false;  ///< within r + tolerance: the cycle stops (kStartInCollision)
  std::string reason;         ///< why, when in_collision
};
StartCheck checkStart(const ObstacleIndex& obstacles, const Parameters& params,
                      double escape_tolerance);

/// The previous solution at the present: its value, velocity and acceleration `elapsed` after
/// its start (cycle frame), while the robot follows it.
struct PreviousAtNow {
  const UniformBSpline* spline = nullptr;  ///< in the planning frame
  double elapsed = 0.0;                    ///< [s], in [0, duration)
};

/// Step 1, the start state: velocity v_start along the heading, v_start the previous plan's
/// speed now while it is followed (else the measured speed), acceleration = the previous plan's
/// normal acceleration now (continuous curvature) + a tangential part that closes the gap to the
/// path speed in 1 s (at most a_max / 2), clamped to a_max. Below 0.05 m/s the curve leaves along
/// a_max / 2 times the heading, bent away from the obstacle when escaping.
BoundaryState startState(double heading, double measured_speed, double path_speed,
                         const std::optional<PreviousAtNow>& previous, bool escaping,
                         const ObstacleIndex& obstacles, const Parameters& params);

/// The time in [t_guess - window, t_guess + window] ∩ [0, duration) at which `curve` comes
/// closest to `point` (sampled every 0.01 s, refined by a parabola through the best sample and
/// its neighbours): where a robot that follows the curve by its shape, not by its timing, is on it.
/// @pre window > 0.
double closestTime(const UniformBSpline& curve, const Eigen::Vector2d& point, double t_guess,
                   double window);

/// Step 1 with start_on_previous_plan: the previous plan's state at the robot in the cycle frame
/// (position p(elapsed) - origin, velocity p'(elapsed), acceleration p''(elapsed), `elapsed` the
/// closest point's time, closestTime), so that the new plan continues the previous one with
/// continuous position, velocity and acceleration. The trackers follow /local_plan by its shape
/// (projection of the robot on it), so the closest point, not the point due now, is where the
/// robot is: a robot lagging the plan's timing would otherwise drift back along it. nullopt
/// (the plan starts at the robot, startState) without the extension, escaping, when the robot
/// is farther than plan_start_max_deviation from that point, or when the previous plan is slower
/// there than 0.05 m/s (from rest the curve must leave along the robot's heading).
/// @pre previous.spline not null, elapsed in [0, duration).
std::optional<BoundaryState> startOnPreviousPlan(const PreviousAtNow& previous,
                                                 const Eigen::Vector2d& origin, bool escaping,
                                                 const Parameters& params);

/// Unit gradient of the obstacle distance at q by central differences (0 where it is flat).
Eigen::Vector2d distanceGradient(const ObstacleIndex& obstacles, const Eigen::Vector2d& q);

/// Steps 2-3 on Phi_0's control points: the collision set, A* and the anchors. Escaping, the
/// control points of the first segments (indices p .. 3p - 1) join the collision set, so that
/// they are anchored on the guiding path instead of pulled back past the obstacle they are beside.
FrontEndResult frontEndOnReference(FrontEnd& front_end, const Eigen::Matrix2Xd& reference,
                                   int degree, const ObstacleIndex& obstacles, bool escaping);

/// The guiding path for output (planning frame): Phi_0's control polygon with every colliding
/// run replaced by its A* path.
std::vector<Eigen::Vector2d> guidePath(const Eigen::Matrix2Xd& reference, const FrontEndResult& fe,
                                       const Eigen::Vector2d& origin);

/// Step 5, the initial guess: the shifted previous solution when there is one (hot start), else
/// Phi_0 with every anchored control point on its anchor (cold start).
Eigen::Matrix2Xd initialGuess(const Eigen::Matrix2Xd& reference,
                              const std::vector<CollisionAnchor>& anchors,
                              const std::optional<Eigen::Matrix2Xd>& shifted_previous);

/// Step 6, a retry after the post-check found the curve too close at `hit_time`: the anchors of
/// the control points supporting that segment (segment .. segment + p) move away from the
/// obstacle by the clearance the curve lacks there, d_safe + margin - d(hit), along the distance
/// gradient (an anchored point that fell short of its anchor would otherwise be pulled to the
/// same place again). Returns the segment index.
int pushAnchorsAway(std::vector<CollisionAnchor>& anchors, const UniformBSpline& curve,
                    double hit_time, const ObstacleIndex& obstacles, const Parameters& params);

/// Indices segment .. segment + p marked (the control points supporting one curve segment).
std::vector<bool> segmentSupport(int control_points, int segment, int degree);

/// Step 6, the fallback for a collision left after the retries: the plan's samples up to
/// kStopBeforeCollision (0.3 m) before the collision, braking to rest there, when that point is
/// farther than the robot needs to brake from `speed` (+ 0.3 m); nullopt otherwise (stop now).
/// @pre samples not empty, stamped from start_time.
struct BrakingPlan {
  std::vector<TrajectorySample> samples;
  double stop_distance = 0.0;  ///< arc length to the rest point [m]
};
std::optional<BrakingPlan> brakeBeforeCollision(const std::vector<TrajectorySample>& samples,
                                                double start_time, double hit_time, double speed,
                                                double max_acceleration);

}  // namespace orchard_nav::planner::replan
