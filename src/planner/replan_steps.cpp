#include "orchard_nav/planner/replan_steps.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "orchard_nav/planner/trajectory_output.hpp"

namespace orchard_nav::planner::replan {
namespace {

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

}  // namespace

StartCheck checkStart(const ObstacleIndex& obstacles, const Parameters& params,
                      double escape_tolerance) {
  const double d_safe = params.safeDistance();
  const double tolerance = std::max(escape_tolerance, 2.0 * params.check_min_step);
  StartCheck check;
  check.distance = obstacles.nearestDistance(Eigen::Vector2d::Zero());
  check.clearance = d_safe;
  if (check.distance < d_safe + tolerance) {
    const double r = params.circumscribedRadius();
    if (check.distance <= r + tolerance) {
      std::ostringstream os;
      os << "robot is " << check.distance << " m from an obstacle, within its circumscribed radius "
         << r << " m + " << tolerance << " m (d_safe = " << d_safe << " m)";
      check.in_collision = true;
      check.reason = os.str();
      return check;
    }
    check.clearance = std::min(d_safe, check.distance - tolerance);
  }
  check.escaping = check.clearance < d_safe;
  return check;
}

Eigen::Vector2d distanceGradient(const ObstacleIndex& obstacles, const Eigen::Vector2d& q) {
  constexpr double h = 0.01;
  const Eigen::Vector2d dx(h, 0.0), dy(0.0, h);
  const Eigen::Vector2d g(obstacles.nearestDistance(q + dx) - obstacles.nearestDistance(q - dx),
                          obstacles.nearestDistance(q + dy) - obstacles.nearestDistance(q - dy));
  const double norm = g.norm();
  return norm > 1e-12 ? Eigen::Vector2d(g / norm) : Eigen::Vector2d::Zero();
}

BoundaryState startState(double heading_angle, double measured_speed, double path_speed,
                         const std::optional<PreviousAtNow>& previous, bool escaping,
                         const ObstacleIndex& obstacles, const Parameters& params) {
  // The normal acceleration (hence the curvature) the previous plan has now, so that consecutive
  // plans join with continuous curvature: with a = 0 every plan would leave straight along the
  // heading and a tracker that follows only the first decimetres of each plan would never start
  // turning (EGO-Planner likewise starts from the previous trajectory's state). The tangential
  // part steers the speed back to the task path's: with 0 every plan would start at the measured
  // speed with zero slope, the tracker would follow that, and a robot slowed down once (by a
  // detour) would never speed up again. The start speed, likewise, is the previous plan's while
  // the robot follows it: taken from odometry, a tracker that lags (actuator lag) would make each
  // plan start slower than the last.
  const double a_max = params.max_acceleration;
  const Eigen::Vector2d heading(std::cos(heading_angle), std::sin(heading_angle));
  const double v0 = std::max(0.0, measured_speed);
  double v_start = v0;
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  if (previous && params.start_from_previous_plan) {
    const Eigen::Vector2d normal(-heading.y(), heading.x());
    v_start = previous->spline->derivative(previous->elapsed, 1).norm();
    a = normal.dot(previous->spline->derivative(previous->elapsed, 2)) * normal;
  }
  if (params.start_speed_recovery) {
    a += std::clamp((path_speed - v_start) / kSpeedRecoveryTime, -kSpeedRecoveryShare,
                    kSpeedRecoveryShare) *
         a_max * heading;
  }
  if (a.norm() > a_max) a *= a_max / a.norm();
  BoundaryState start;
  start.velocity = v_start * heading;
  start.acceleration = a;
  if (v0 < kStandstillSpeed) {
    // From rest the curve leaves along this acceleration. Escaping (step 0), a heading towards
    // the obstacle is bent onto its tangent and a little away (the tracker turns in place first),
    // since straight ahead would come closer than the start.
    Eigen::Vector2d leave = heading;
    if (escaping) {
      const Eigen::Vector2d away = distanceGradient(obstacles, Eigen::Vector2d::Zero());
      const double towards = std::min(0.0, leave.dot(away));
      const Eigen::Vector2d bent = leave - towards * away + kEscapeAwayShare * away;
      if (bent.norm() > 1e-9) leave = bent.normalized();
    }
    start.acceleration = 0.5 * a_max * leave;
  }
  return start;
}

double closestTime(const UniformBSpline& curve, const Eigen::Vector2d& point, double t_guess,
                   double window) {
  constexpr double kStep = 0.01;
  const double t_end = std::max(0.0, curve.duration() - 1e-9);
  const double lo = std::clamp(t_guess - window, 0.0, t_end);
  const double hi = std::clamp(t_guess + window, 0.0, t_end);
  auto distance2 = [&](double t) { return (curve.value(t) - point).squaredNorm(); };
  double best_t = lo;
  double best = distance2(lo);
  for (double t = lo + kStep; t <= hi; t += kStep) {
    const double d = distance2(t);
    if (d < best) {
      best = d;
      best_t = t;
    }
  }
  if (best_t - kStep < lo || best_t + kStep > hi) return best_t;
  const double before = distance2(best_t - kStep);
  const double after = distance2(best_t + kStep);
  const double curvature = before - 2.0 * best + after;
  if (curvature <= 0.0) return best_t;
  return std::clamp(best_t + 0.5 * kStep * (before - after) / curvature, lo, hi);
}

std::optional<BoundaryState> startOnPreviousPlan(const PreviousAtNow& previous,
                                                 const Eigen::Vector2d& origin, bool escaping,
                                                 const Parameters& params) {
  if (!params.start_on_previous_plan || escaping) return std::nullopt;
  const UniformBSpline& plan = *previous.spline;
  BoundaryState start;
  start.position = plan.value(previous.elapsed) - origin;
  if (start.position.norm() > params.plan_start_max_deviation) return std::nullopt;
  start.velocity = plan.derivative(previous.elapsed, 1);
  if (start.velocity.norm() < kStandstillSpeed) return std::nullopt;
  start.acceleration = plan.derivative(previous.elapsed, 2);
  return start;
}

FrontEndResult frontEndOnReference(FrontEnd& front_end, const Eigen::Matrix2Xd& reference,
                                   int degree, const ObstacleIndex& obstacles, bool escaping) {
  const int n = static_cast<int>(reference.cols());
  std::vector<bool> forced;
  if (escaping) {
    forced.assign(n, false);
    for (int i = degree; i < std::min(n, 3 * degree); ++i) forced[i] = true;
  }
  return front_end.run(reference, degree, degree, obstacles, {}, forced);
}

std::vector<Eigen::Vector2d> guidePath(const Eigen::Matrix2Xd& reference, const FrontEndResult& fe,
                                       const Eigen::Vector2d& origin) {
  std::vector<Eigen::Vector2d> out;
  std::size_t run = 0;
  for (int i = 0; i < reference.cols(); ++i) {
    if (run < fe.runs.size() && i == fe.runs[run].first) {
      for (const auto& g : fe.guide_paths[run]) out.push_back(g + origin);
      i = fe.runs[run].second;
      ++run;
      continue;
    }
    out.push_back(reference.col(i) + origin);
  }
  return out;
}

Eigen::Matrix2Xd initialGuess(const Eigen::Matrix2Xd& reference,
                              const std::vector<CollisionAnchor>& anchors,
                              const std::optional<Eigen::Matrix2Xd>& shifted_previous) {
  if (shifted_previous) return *shifted_previous;
  Eigen::Matrix2Xd q = reference;
  for (const auto& a : anchors) q.col(a.index) = a.anchor;
  return q;
}

int pushAnchorsAway(std::vector<CollisionAnchor>& anchors, const UniformBSpline& curve,
                    double hit_time, const ObstacleIndex& obstacles, const Parameters& params) {
  const int p = curve.degree();
  const int n = static_cast<int>(curve.controlPoints().cols());
  const int segment = std::clamp(static_cast<int>(hit_time / params.knot_interval), 0, n - p - 1);
  if (!params.retry_push_anchors) return segment;
  const Eigen::Vector2d at_hit = curve.value(hit_time);
  const double lack =
      params.safeDistance() + params.clearance_margin - obstacles.nearestDistance(at_hit);
  if (lack <= 0.0) return segment;
  const Eigen::Vector2d away = distanceGradient(obstacles, at_hit);
  for (auto& a : anchors) {
    if (a.index >= segment && a.index <= segment + p) a.anchor += lack * away;
  }
  return segment;
}

std::vector<bool> segmentSupport(int control_points, int segment, int degree) {
  std::vector<bool> marked(control_points, false);
  for (int i = std::max(0, segment); i <= std::min(control_points - 1, segment + degree); ++i) {
    marked[i] = true;
  }
  return marked;
}

std::optional<BrakingPlan> brakeBeforeCollision(const std::vector<TrajectorySample>& samples,
                                                double start_time, double hit_time, double speed,
                                                double max_acceleration) {
  double s_hit = 0.0;
  for (std::size_t k = 1; k < samples.size() && samples[k].t - start_time < hit_time; ++k) {
    s_hit += std::hypot(samples[k].x - samples[k - 1].x, samples[k].y - samples[k - 1].y);
  }
  const double s_stop = s_hit - kStopBeforeCollision;
  const double v0 = std::max(0.0, speed);
  if (s_stop <= v0 * v0 / (2.0 * max_acceleration) + kStopBeforeCollision) return std::nullopt;
  return BrakingPlan{brakeToStopAt(samples, s_stop, max_acceleration), s_stop};
}

}  // namespace orchard_nav::planner::replan
