#include "orchard_nav/planner/local_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>

#include "orchard_nav/planner/collision_check.hpp"
#include "orchard_nav/planner/cost_terms.hpp"
#include "orchard_nav/planner/hot_start.hpp"
#include "orchard_nav/planner/reference_trajectory.hpp"
#include "orchard_nav/planner/trajectory_optimizer.hpp"
#include "orchard_nav/planner/trajectory_output.hpp"

namespace orchard_nav::planner {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Unit gradient of the obstacle distance at q by central differences (0 where it is flat).
Eigen::Vector2d distanceGradient(const ObstacleIndex& obstacles, const Eigen::Vector2d& q) {
  constexpr double h = 0.01;
  const Eigen::Vector2d dx(h, 0.0), dy(0.0, h);
  const Eigen::Vector2d g(obstacles.nearestDistance(q + dx) - obstacles.nearestDistance(q - dx),
                          obstacles.nearestDistance(q + dy) - obstacles.nearestDistance(q - dy));
  const double norm = g.norm();
  return norm > 1e-12 ? Eigen::Vector2d(g / norm) : Eigen::Vector2d::Zero();
}

/// Below this speed [m/s] the start state gets a forward acceleration instead, so that the curve
/// still leaves along the heading.
constexpr double kStandstillSpeed = 0.05;

/// Escaping from rest: share of the away-from-obstacle direction added to the leaving direction.
constexpr double kEscapeAwayShare = 0.3;

/// The start's tangential acceleration closes the gap to the path speed in this time [s], at
/// most this share of a_max.
constexpr double kSpeedRecoveryTime = 1.0;
constexpr double kSpeedRecoveryShare = 0.5;

/// A collision left on the curve far ahead: the plan brakes to rest this much before it [m].
constexpr double kStopBeforeCollision = 0.3;

/// Escaping: retries allowed beyond Parameters::max_retries.
constexpr int kEscapeExtraRetries = 4;

}  // namespace

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSuccess:
      return "success";
    case PlanStatus::kGoalReached:
      return "goal_reached";
    case PlanStatus::kBlocked:
      return "blocked";
    case PlanStatus::kCollisionUnresolved:
      return "collision_unresolved";
    case PlanStatus::kCollisionAhead:
      return "collision_ahead";
    case PlanStatus::kStartInCollision:
      return "start_in_collision";
    case PlanStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

std::optional<std::string> validateRequest(const PlanningRequest& r, const Parameters& params) {
  if (!isFinite(r.pose)) return "robot pose is not finite";
  if (!std::isfinite(r.speed)) return "robot speed is not finite";
  if (!std::isfinite(r.time)) return "request time is not finite";
  if (r.path.size() < 2)
    return "task path needs at least 2 points, got " + std::to_string(r.path.size());
  if (r.path.size() > static_cast<std::size_t>(params.max_path_points)) {
    return "task path has " + std::to_string(r.path.size()) +
           " points, more than max_path_points = " + std::to_string(params.max_path_points);
  }
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    if (!r.path[i].allFinite()) return "task path point " + std::to_string(i) + " is not finite";
  }
  if (!r.path_speeds.empty()) {
    if (r.path_speeds.size() != r.path.size()) {
      return "path_speeds has " + std::to_string(r.path_speeds.size()) + " values for " +
             std::to_string(r.path.size()) + " path points";
    }
    for (std::size_t i = 0; i < r.path_speeds.size(); ++i) {
      if (!std::isfinite(r.path_speeds[i]) || r.path_speeds[i] < 0.0) {
        return "path speed " + std::to_string(i) + " is not finite and >= 0";
      }
    }
  }
  const std::size_t n_obs = r.obstacle_points.size() + r.obstacle_points_2d.size();
  if (n_obs > static_cast<std::size_t>(params.max_obstacle_points)) {
    return "obstacle cloud has " + std::to_string(n_obs) +
           " points, more than max_obstacle_points = " + std::to_string(params.max_obstacle_points);
  }
  for (std::size_t i = 0; i < r.obstacle_points.size(); ++i) {
    if (!r.obstacle_points[i].allFinite())
      return "obstacle point " + std::to_string(i) + " is not finite";
  }
  for (std::size_t i = 0; i < r.obstacle_points_2d.size(); ++i) {
    if (!r.obstacle_points_2d[i].allFinite()) {
      return "planar obstacle point " + std::to_string(i) + " is not finite";
    }
  }
  return std::nullopt;
}

LocalPlanner::LocalPlanner(const Parameters& params)
    : params_((params.validate(), params)),
      front_end_(params.safeDistance(), params.astar_resolution, params.clearance_margin) {}

PlanningResult LocalPlanner::plan(const PlanningRequest& request) {
  const auto t0 = Clock::now();
  PlanningResult result;
  if (auto why = validateRequest(request, params_)) {
    result.status = PlanStatus::kInvalidInput;
    result.reason = *why;
    if (isFinite(request.pose)) {
      result.samples =
          stoppingTrajectory(request.pose, 0.0, params_.max_acceleration, params_.output_spacing,
                             std::isfinite(request.time) ? request.time : 0.0);
    }
    previous_.reset();
    return result;
  }
  try {
    result = planValidated(request);
  } catch (const std::exception& e) {
    // Invariant violations inside the planner must still never move the robot.
    result = PlanningResult{};
    result.status = PlanStatus::kInvalidInput;
    result.reason = std::string("planner error: ") + e.what();
    result.samples =
        stoppingTrajectory(request.pose, std::max(0.0, request.speed), params_.max_acceleration,
                           params_.output_spacing, request.time);
  }
  if (!result.ok() && result.status != PlanStatus::kCollisionAhead) previous_.reset();
  result.stats.total_time = secondsSince(t0);
  result.stats.front_end_time = result.stats.total_time - result.stats.optimization_time;
  return result;
}

PlanningResult LocalPlanner::planValidated(const PlanningRequest& request) {
  const Parameters& P = params_;
  const int p = P.spline_degree;
  const double d_safe = P.safeDistance();
  const Eigen::Vector2d origin(request.pose.x, request.pose.y);
  const double v0 = std::max(0.0, request.speed);
  PlanningResult result;
  auto stop = [&](PlanStatus status, std::string reason) {
    result.status = status;
    result.reason = std::move(reason);
    result.samples =
        stoppingTrajectory(request.pose, v0, P.max_acceleration, P.output_spacing, request.time);
    result.trajectory.reset();
    return result;
  };

  // Everything below works in a frame translated to the robot (numerically and for the
  // L-BFGS relative tolerance), and is translated back on output.
  const PathWindow window = extractPathWindow(request, P, origin);
  if (window.reaches_path_end && window.remaining_length <= P.output_spacing) {
    return stop(PlanStatus::kGoalReached, "end of the task path reached");
  }

  // Local window: the planned part of the path and the robot, with a margin.
  Eigen::Vector2d lo = Eigen::Vector2d::Zero();
  Eigen::Vector2d hi = Eigen::Vector2d::Zero();
  for (const auto& q : window.points) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  lo.array() -= P.window_margin;
  hi.array() += P.window_margin;
  std::vector<Eigen::Vector2d> local_points;
  local_points.reserve(request.obstacle_points.size() + request.obstacle_points_2d.size());
  auto keep = [&](const Eigen::Vector2d& q) {
    if ((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all())
      local_points.push_back(q);
  };
  for (const auto& q : request.obstacle_points) keep(q.head<2>().cast<double>() - origin);
  for (const auto& q : request.obstacle_points_2d) keep(q - origin);
  result.stats.obstacle_points = static_cast<int>(local_points.size());
  obstacles_.build(std::move(local_points));
  front_end_.beginCycle(&obstacles_.points(), lo, hi, origin);

  // Step 0: a start within d_safe (+ tolerance) but clear of the footprint escapes: the plan must
  // keep min(d_safe, d_start - tolerance), never closer than now, until it is out of d_safe.
  const double d_start = obstacles_.nearestDistance(Eigen::Vector2d::Zero());
  const double tolerance = std::max(kEscapeTolerance, 2.0 * P.check_min_step);
  double start_clearance = d_safe;
  if (d_start < d_safe + tolerance) {
    const double r = P.circumscribedRadius();
    if (d_start <= r + tolerance) {
      std::ostringstream os;
      os << "robot is " << d_start << " m from an obstacle, within its circumscribed radius " << r
         << " m + " << tolerance << " m (d_safe = " << d_safe << " m)";
      return stop(PlanStatus::kStartInCollision, os.str());
    }
    start_clearance = std::min(d_safe, d_start - tolerance);
  }
  result.stats.start_clearance = start_clearance;

  const Eigen::Vector2d heading(std::cos(request.pose.theta), std::sin(request.pose.theta));
  BoundaryState start;
  // The normal acceleration (hence the curvature) the previous plan has now, so that consecutive
  // plans join with continuous curvature: with a = 0 every plan would leave straight along the
  // heading and a tracker that follows only the first decimetres of each plan would never start
  // turning (EGO-Planner likewise starts from the previous trajectory's state). The tangential
  // part steers the speed back to the task path's: with 0 every plan would start at the measured
  // speed with zero slope, the tracker would follow that, and a robot slowed down once (by a
  // detour) would never speed up again. Clamped to a_max.
  // The previous solution serves (start state here, initial guess below) while the robot is on it.
  const bool previous_usable =
      P.hot_start && previous_ && request.time >= previous_->start_time &&
      request.time - previous_->start_time < previous_->spline.duration() &&
      (previous_->spline.value(request.time - previous_->start_time) - origin).norm() <=
          P.hot_start_max_deviation;
  // The start speed, likewise, is the previous plan's while the robot follows it: taken from
  // odometry, a tracker that lags (actuator lag) would make each plan start slower than the last.
  double v_start = v0;
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  if (previous_usable) {
    const double elapsed = request.time - previous_->start_time;
    const Eigen::Vector2d normal(-heading.y(), heading.x());
    v_start = previous_->spline.derivative(elapsed, 1).norm();
    a = normal.dot(previous_->spline.derivative(elapsed, 2)) * normal;
  }
  a += std::clamp((window.speeds.front() - v_start) / kSpeedRecoveryTime, -kSpeedRecoveryShare,
                  kSpeedRecoveryShare) *
       P.max_acceleration * heading;
  start.velocity = v_start * heading;
  if (a.norm() > P.max_acceleration) a *= P.max_acceleration / a.norm();
  start.acceleration = a;
  if (v0 < kStandstillSpeed) {
    // From rest the curve leaves along this acceleration. Escaping (step 0), a heading towards
    // the obstacle is bent onto its tangent and a little away (the tracker turns in place first),
    // since straight ahead would come closer than the start.
    Eigen::Vector2d leave = heading;
    if (start_clearance < d_safe) {
      const Eigen::Vector2d away = distanceGradient(obstacles_, Eigen::Vector2d::Zero());
      const double towards = std::min(0.0, leave.dot(away));
      const Eigen::Vector2d bent = leave - towards * away + kEscapeAwayShare * away;
      if (bent.norm() > 1e-9) leave = bent.normalized();
    }
    start.acceleration = 0.5 * P.max_acceleration * leave;
  }
  auto is_free = [&](const Eigen::Vector2d& q) { return obstacles_.nearestDistance(q) >= d_safe; };
  std::optional<ReferenceTrajectory> reference = buildReference(window, start, P, is_free);
  if (!reference) return stop(PlanStatus::kBlocked, "no collision-free end point on the task path");
  const Eigen::Matrix2Xd& q_ref = reference->spline.controlPoints();
  const int n = static_cast<int>(q_ref.cols());

  // Front-end on Phi_0.
  // Escaping (step 0): the control points of the first segments join the collision set from the
  // start, so that they get anchors on the guiding path, which keeps the margin where there is
  // room, instead of being pulled back to the task path past the obstacle they are beside.
  std::vector<bool> escape_forced;
  if (start_clearance < d_safe) {
    escape_forced.assign(n, false);
    for (int i = p; i < std::min(n, 3 * p); ++i) escape_forced[i] = true;
  }
  FrontEndResult fe = front_end_.run(q_ref, p, p, obstacles_, {}, escape_forced);
  result.stats.astar_expansions += fe.expansions;
  if (!fe.feasible) return stop(PlanStatus::kBlocked, fe.reason);
  std::vector<CollisionAnchor> anchors = fe.anchors;
  std::vector<bool> anchored(n, false);
  for (const auto& a : anchors) anchored[a.index] = true;

  // Guiding path for output: Phi_0's control polygon with the colliding runs replaced.
  {
    std::size_t run = 0;
    for (int i = 0; i < n; ++i) {
      if (run < fe.runs.size() && i == fe.runs[run].first) {
        for (const auto& g : fe.guide_paths[run]) result.guide_path.push_back(g + origin);
        i = fe.runs[run].second;
        ++run;
        continue;
      }
      result.guide_path.push_back(q_ref.col(i) + origin);
    }
  }

  // Initial guess.
  Eigen::Matrix2Xd q = q_ref;
  if (previous_usable) {
    q = shiftPreviousSolution(previous_->spline, request.time - previous_->start_time, origin,
                              *reference)
            .controlPoints();
    result.stats.hot_started = true;
  }
  if (!result.stats.hot_started) {
    for (const auto& a : anchors) q.col(a.index) = a.anchor;
  }

  // Optimise, check, retry.
  CostWeights weights{P.lambda_smoothness, P.lambda_collision, P.lambda_feasibility,
                      P.lambda_curvature,  P.lambda_path,      P.lambda_clearance};
  const SmoothnessCost smoothness(P.knot_interval);
  const FeasibilityCost feasibility(P.knot_interval, P.max_speed, P.max_acceleration,
                                    P.lambda_velocity, P.lambda_acceleration);
  const CurvatureCost curvature(P.curvature_max);
  const ClearanceCost clearance(obstacles_, p, d_safe + P.clearance_margin);
  const Eigen::VectorXd accel_weights = startAccelerationWeights(p, P.knot_interval);
  double budget = P.max_solve_time;
  // Escaping (step 0) the curve must bend away within the first segments, which takes a few
  // more anchor updates than an ordinary detour (still within the time budget).
  const int retry_limit = P.max_retries + (start_clearance < d_safe ? kEscapeExtraRetries : 0);
  for (int attempt = 0;; ++attempt) {
    std::vector<bool> attracted(n);
    for (int i = 0; i < n; ++i) attracted[i] = !anchored[i];
    const TrajectoryCost cost(smoothness, CollisionCost(anchors), feasibility, curvature, weights,
                              PathAttractionCost(q_ref, std::move(attracted)), &clearance);
    const auto t_opt = Clock::now();
    const OptimizerReport rep =
        optimizeControlPoints(cost, q, p, p,
                              {P.max_iterations, P.gradient_tolerance, P.relative_cost_tolerance,
                               std::max(budget, 1e-6), accel_weights});
    const double spent = secondsSince(t_opt);
    budget -= spent;
    result.stats.optimization_time += spent;
    result.stats.iterations += rep.iterations;
    result.stats.evaluations += rep.evaluations;
    result.stats.retries = attempt;

    UniformBSpline spline(q, p, P.knot_interval);
    const std::optional<double> hit =
        firstCollisionTime(spline, obstacles_, d_safe, P.check_min_step, start_clearance);
    if (!hit) {
      result.status = PlanStatus::kSuccess;
      result.stats.colliding_points = static_cast<int>(anchors.size());
      result.samples =
          sampleTrajectory(spline, origin, request.time, P.output_spacing, request.pose.theta);
      Eigen::Matrix2Xd world = q;
      world.colwise() += origin;
      result.trajectory = UniformBSpline(world, p, P.knot_interval);
      previous_ = PreviousSolution{*result.trajectory, request.time};
      return result;
    }
    if (attempt >= retry_limit || budget <= 0.0) {
      std::ostringstream os;
      const Eigen::Vector2d at = spline.value(*hit) + origin;
      os << "trajectory still within d_safe of an obstacle at t = " << *hit << " s (x = " << at.x()
         << ", y = " << at.y() << ") after " << attempt << " retries";
      // A collision farther ahead than the robot needs to brake does not stop it now: it follows
      // the clear part and brakes before the collision unless a later cycle resolves it.
      std::vector<TrajectorySample> clear =
          sampleTrajectory(spline, origin, request.time, P.output_spacing, request.pose.theta);
      double s_hit = 0.0;
      for (std::size_t k = 1; k < clear.size() && clear[k].t - request.time < *hit; ++k) {
        s_hit += std::hypot(clear[k].x - clear[k - 1].x, clear[k].y - clear[k - 1].y);
      }
      const double s_stop = s_hit - kStopBeforeCollision;
      if (s_stop > v0 * v0 / (2.0 * P.max_acceleration) + kStopBeforeCollision) {
        result.status = PlanStatus::kCollisionAhead;
        result.reason = os.str() + "; braking to rest " + std::to_string(s_stop) + " m ahead";
        result.samples = brakeToStopAt(clear, s_stop, P.max_acceleration);
        Eigen::Matrix2Xd world = q;
        world.colwise() += origin;
        result.trajectory = UniformBSpline(world, p, P.knot_interval);
        previous_ = PreviousSolution{*result.trajectory, request.time};
        return result;
      }
      return stop(PlanStatus::kCollisionUnresolved, os.str());
    }
    // Retry: the control points supporting the colliding segment join the collision set, and
    // the anchors they already have move away from the obstacle by the clearance the curve
    // lacks there (d_safe + margin - d(hit), along the distance gradient): an anchored point
    // that fell short of its anchor would otherwise be pulled to the same place again.
    const int segment = std::clamp(static_cast<int>(*hit / P.knot_interval), 0, n - p - 1);
    const Eigen::Vector2d at_hit = spline.value(*hit);
    const double lack = d_safe + P.clearance_margin - obstacles_.nearestDistance(at_hit);
    const Eigen::Vector2d away = distanceGradient(obstacles_, at_hit);
    for (auto& a : anchors) {
      if (a.index >= segment && a.index <= segment + p && lack > 0.0) a.anchor += lack * away;
    }
    std::vector<bool> forced(n, false);
    for (int i = segment; i <= segment + p; ++i) forced[i] = true;
    FrontEndResult more = front_end_.run(q, p, p, obstacles_, anchored, forced);
    result.stats.astar_expansions += more.expansions;
    if (!more.feasible) return stop(PlanStatus::kBlocked, more.reason);
    for (const auto& a : more.anchors) {
      anchors.push_back(a);
      anchored[a.index] = true;
    }
    weights.collision *= P.retry_collision_gain;
  }
}

}  // namespace orchard_nav::planner
