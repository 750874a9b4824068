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
#include "orchard_nav/planner/replan_steps.hpp"
#include "orchard_nav/planner/trajectory_optimizer.hpp"
#include "orchard_nav/planner/trajectory_output.hpp"

namespace orchard_nav::planner {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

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

namespace {

FusedMapSettings mapSettings(const Parameters& P) {
  FusedMapSettings s;
  s.resolution = P.astar_resolution;
  s.window_radius = P.map_window_radius;
  s.prob_hit = P.map_prob_hit;
  s.prob_miss = P.map_prob_miss;
  s.clamp_min = P.map_clamp_min;
  s.clamp_max = P.map_clamp_max;
  s.point_spacing = P.map_point_spacing;
  s.miss_height_tolerance = P.map_miss_height_tolerance;
  return s;
}

}  // namespace

LocalPlanner::LocalPlanner(const Parameters& params)
    : params_((params.validate(), params)),
      front_end_(params.safeDistance(), params.astar_resolution, params.clearance_margin,
                 params.astar_two_tier, params.astar_side_hysteresis),
      map_(mapSettings(params)) {
  front_end_.setObstacles(&map_obstacles_.points(), map_.windowLow(), map_.windowHigh());
  front_end_on_map_ = true;
}

bool LocalPlanner::updateMap(const std::vector<Eigen::Vector3f>& points,
                             const Eigen::Vector3d& sensor_origin) {
  if (points.size() > static_cast<std::size_t>(params_.max_obstacle_points) ||
      !sensor_origin.allFinite()) {
    return false;
  }
  map_.integrate(points, sensor_origin);
  map_obstacles_.build(map_.occupiedPoints());
  front_end_.setObstacles(&map_obstacles_.points(), map_.windowLow(), map_.windowHigh());
  front_end_.occupancy();  // built here, once per cloud, not inside the first replan needing A*
  front_end_on_map_ = true;
  return true;
}

void LocalPlanner::clearMap() {
  map_.clear();
  map_obstacles_.build({});
  front_end_.setObstacles(&map_obstacles_.points(), map_.windowLow(), map_.windowHigh());
  front_end_on_map_ = true;
}

ObstacleIndex& LocalPlanner::cycleObstacles(const PlanningRequest& request,
                                            const Eigen::Vector2d& origin,
                                            const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  if (request.obstacle_points.empty() && request.obstacle_points_2d.empty()) {
    if (!front_end_on_map_) {
      front_end_.setObstacles(&map_obstacles_.points(), map_.windowLow(), map_.windowHigh());
      front_end_on_map_ = true;
    }
    map_obstacles_.setQueryOffset(origin);
    return map_obstacles_;
  }
  // The request's own points (and the map's) within the planning window, for this cycle only.
  const Eigen::Vector2d window_lo = lo + origin, window_hi = hi + origin;
  std::vector<Eigen::Vector2d> points;
  points.reserve(map_obstacles_.points().size() + request.obstacle_points.size() +
                 request.obstacle_points_2d.size());
  auto keep = [&](const Eigen::Vector2d& q) {
    if ((q.array() >= window_lo.array()).all() && (q.array() <= window_hi.array()).all())
      points.push_back(q);
  };
  for (const auto& q : map_obstacles_.points()) keep(q);
  for (const auto& q : request.obstacle_points) keep(q.head<2>().cast<double>());
  for (const auto& q : request.obstacle_points_2d) keep(q);
  request_obstacles_.build(std::move(points));
  request_obstacles_.setQueryOffset(origin);
  front_end_.setObstacles(&request_obstacles_.points(), window_lo, window_hi);
  front_end_on_map_ = false;
  return request_obstacles_;
}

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

std::optional<replan::PreviousAtNow> LocalPlanner::previousAtNow(const PlanningRequest& request,
                                                                 const Eigen::Vector2d& origin,
                                                                 double max_deviation) const {
  if (!previous_ || request.time < previous_->start_time) return std::nullopt;
  const double elapsed = request.time - previous_->start_time;
  if (elapsed >= previous_->spline.duration()) return std::nullopt;
  if ((previous_->spline.value(elapsed) - origin).norm() > max_deviation) return std::nullopt;
  return replan::PreviousAtNow{&previous_->spline, elapsed};
}

std::optional<replan::PreviousAtNow> LocalPlanner::previousAtRobot(
    const PlanningRequest& request, const Eigen::Vector2d& origin) const {
  // The robot may lag or lead the previous plan's timing by a few tenths of a second (a tracker
  // that follows its shape); the closest point is searched this far either side of now [s].
  constexpr double kTimingWindow = 2.0;
  if (!previous_ || request.time < previous_->start_time) return std::nullopt;
  const double now = request.time - previous_->start_time;
  if (now >= previous_->spline.duration()) return std::nullopt;
  return replan::PreviousAtNow{&previous_->spline,
                               replan::closestTime(previous_->spline, origin, now, kTimingWindow)};
}

PlanningResult LocalPlanner::accept(PlanningResult result, const Eigen::Matrix2Xd& q,
                                    const PlanningRequest& request,
                                    std::vector<TrajectorySample> samples) {
  result.samples = std::move(samples);
  Eigen::Matrix2Xd world = q;
  world.colwise() += Eigen::Vector2d(request.pose.x, request.pose.y);
  result.trajectory = UniformBSpline(world, params_.spline_degree, params_.knot_interval);
  previous_ = PreviousSolution{*result.trajectory, request.time};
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
  ObstacleIndex& obstacles = cycleObstacles(request, origin, lo, hi);
  result.stats.obstacle_points = static_cast<int>(obstacles.points().size());
  front_end_.beginCycle(origin);

  // Step 0: the start's clearance.
  const replan::StartCheck start_check = replan::checkStart(obstacles, P, kEscapeTolerance);
  if (start_check.in_collision) return stop(PlanStatus::kStartInCollision, start_check.reason);
  result.stats.start_clearance = start_check.clearance;

  // Step 1: Phi_0 from the start state (the previous solution serves, for the start state here
  // and the initial guess below, while the robot is on it).
  const std::optional<replan::PreviousAtNow> previous =
      P.hot_start ? previousAtNow(request, origin, P.hot_start_max_deviation) : std::nullopt;
  // The closest-point search (closestTime) only where its result can be used.
  const std::optional<replan::PreviousAtNow> followed =
      P.start_on_previous_plan && !start_check.escaping ? previousAtRobot(request, origin)
                                                        : std::nullopt;
  const std::optional<BoundaryState> on_previous =
      followed ? replan::startOnPreviousPlan(*followed, origin, start_check.escaping, P)
               : std::nullopt;
  result.stats.started_on_previous_plan = on_previous.has_value();
  const BoundaryState start =
      on_previous ? *on_previous
                  : replan::startState(request.pose.theta, request.speed, window.speeds.front(),
                                       previous, start_check.escaping, obstacles, P);
  auto is_free = [&](const Eigen::Vector2d& q) { return obstacles.nearestDistance(q) >= d_safe; };
  // Started on the previous plan, Phi_0 follows the task path from that start's projection.
  const std::optional<ReferenceTrajectory> reference =
      on_previous ? buildReference(extractPathWindow(request, P, origin,
                                                     Eigen::Vector2d(start.position + origin)),
                                   start, P, is_free)
                  : buildReference(window, start, P, is_free);
  if (!reference) return stop(PlanStatus::kBlocked, "no collision-free end point on the task path");
  const Eigen::Matrix2Xd& q_ref = reference->spline.controlPoints();
  const int n = static_cast<int>(q_ref.cols());

  // Steps 2-3: collision set, guiding path, anchors.
  const FrontEndResult fe =
      replan::frontEndOnReference(front_end_, q_ref, p, obstacles, start_check.escaping);
  result.stats.astar_expansions += fe.expansions;
  result.stats.astar_searches += fe.searches;
  result.stats.guides_reused += fe.reused_guides;
  if (!fe.feasible) return stop(PlanStatus::kBlocked, fe.reason);
  std::vector<CollisionAnchor> anchors = fe.anchors;
  std::vector<bool> anchored(n, false);
  for (const auto& a : anchors) anchored[a.index] = true;
  result.guide_path = replan::guidePath(q_ref, fe, origin);

  // Step 5: initial guess.
  std::optional<Eigen::Matrix2Xd> shifted;
  if (previous) {
    // Started on the previous plan, its continuation from the start is the guess.
    const double from = on_previous ? followed->elapsed : previous->elapsed;
    shifted = shiftPreviousSolution(*previous->spline, from, origin, *reference).controlPoints();
  }
  result.stats.hot_started = shifted.has_value();
  Eigen::Matrix2Xd q = replan::initialGuess(q_ref, anchors, shifted);

  // Steps 4-6: optimise, post-check, retry; the fallback when retries run out.
  CostWeights weights{P.lambda_smoothness, P.lambda_collision, P.lambda_feasibility,
                      P.lambda_curvature,  P.lambda_path,      P.lambda_clearance};
  const SmoothnessCost smoothness(P.knot_interval);
  const FeasibilityCost feasibility(P.knot_interval, P.max_speed, P.max_acceleration,
                                    P.lambda_velocity, P.lambda_acceleration);
  const CurvatureCost curvature(P.curvature_max);
  const ClearanceCost clearance(obstacles, p, d_safe + P.clearance_margin);
  const Eigen::VectorXd accel_weights =
      P.free_start_acceleration ? startAccelerationWeights(p, P.knot_interval) : Eigen::VectorXd();
  double budget = P.max_solve_time;
  // Escaping (step 0) the curve must bend away within the first segments, which takes a few
  // more anchor updates than an ordinary detour (still within the time budget).
  const int retry_limit = P.max_retries + (start_check.escaping ? kEscapeExtraRetries : 0);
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

    const UniformBSpline spline(q, p, P.knot_interval);
    const std::optional<double> hit =
        firstCollisionTime(spline, obstacles, d_safe, P.check_min_step, start_check.clearance);
    if (!hit) {
      result.status = PlanStatus::kSuccess;
      result.stats.colliding_points = static_cast<int>(anchors.size());
      return accept(
          std::move(result), q, request,
          sampleTrajectory(spline, origin, request.time, P.output_spacing, request.pose.theta));
    }
    if (attempt >= retry_limit || budget <= 0.0) {
      std::ostringstream os;
      const Eigen::Vector2d at = spline.value(*hit) + origin;
      os << "trajectory still within d_safe of an obstacle at t = " << *hit << " s (x = " << at.x()
         << ", y = " << at.y() << ") after " << attempt << " retries";
      // A collision farther ahead than the robot needs to brake does not stop it now: it follows
      // the clear part and brakes before the collision unless a later cycle resolves it.
      if (!P.brake_before_collision) return stop(PlanStatus::kCollisionUnresolved, os.str());
      std::optional<replan::BrakingPlan> braking = replan::brakeBeforeCollision(
          sampleTrajectory(spline, origin, request.time, P.output_spacing, request.pose.theta),
          request.time, *hit, v0, P.max_acceleration);
      if (!braking) return stop(PlanStatus::kCollisionUnresolved, os.str());
      result.status = PlanStatus::kCollisionAhead;
      result.reason =
          os.str() + "; braking to rest " + std::to_string(braking->stop_distance) + " m ahead";
      return accept(std::move(result), q, request, std::move(braking->samples));
    }
    // Retry: the control points supporting the colliding segment join the collision set, and
    // the anchors they already have move away from the obstacle.
    const int segment = replan::pushAnchorsAway(anchors, spline, *hit, obstacles, P);
    const FrontEndResult more =
        front_end_.run(q, p, p, obstacles, anchored, replan::segmentSupport(n, segment, p));
    result.stats.astar_expansions += more.expansions;
    result.stats.astar_searches += more.searches;
    result.stats.guides_reused += more.reused_guides;
    if (!more.feasible) return stop(PlanStatus::kBlocked, more.reason);
    for (const auto& a : more.anchors) {
      anchors.push_back(a);
      anchored[a.index] = true;
    }
    weights.collision *= P.retry_collision_gain;
  }
}

}  // namespace orchard_nav::planner
