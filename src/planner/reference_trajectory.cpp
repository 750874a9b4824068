#include "orchard_nav/planner/reference_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace orchard_nav::planner {
namespace {

/// Speeds of the task path are floored here so that timing stays finite [m/s].
constexpr double kMinPathSpeed = 0.1;
/// Step of the timed samples Phi_0 is fitted to [m].
constexpr double kTargetSpacing = 0.1;
/// How far the horizon end backs off per try when its control points are not free [m].
constexpr double kEndBackoff = 0.5;
/// Fraction of max_acceleration used to brake towards the end of the task path.
constexpr double kBrakingFraction = 0.5;
/// A robot off the task path (after a detour, or a tracking error) rejoins it over
/// max(kMinRejoinLength, rejoin_length_per_offset * offset) of path length.
constexpr double kMinRejoinLength = 1.0;

/// Weight of the robot's offset from the path at arc length s of a rejoin over `length`: 1 at
/// s = 0, falling to 0 at s = length with zero slope at both ends (half a cosine).
double rejoinWeight(double s, double length) {
  if (s >= length) return 0.0;
  return 0.5 * (1.0 + std::cos(M_PI * s / length));
}

struct PathPointAt {
  Eigen::Vector2d position;
  Eigen::Vector2d tangent;
  double speed;
};

PathPointAt interpolate(const PathWindow& w, double s) {
  const auto& a = w.arc_length;
  const std::size_t n = w.points.size();
  std::size_t k = std::upper_bound(a.begin(), a.end(), s) - a.begin();
  k = std::clamp<std::size_t>(k, 1, n - 1);
  const double seg = a[k] - a[k - 1];
  const double f = seg > 0.0 ? std::clamp((s - a[k - 1]) / seg, 0.0, 1.0) : 0.0;
  PathPointAt out;
  out.position = w.points[k - 1] + f * (w.points[k] - w.points[k - 1]);
  const Eigen::Vector2d d = w.points[k] - w.points[k - 1];
  out.tangent = d.norm() > 0.0 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::UnitX();
  out.speed = w.speeds[k - 1] + f * (w.speeds[k] - w.speeds[k - 1]);
  return out;
}

}  // namespace

PathWindow extractPathWindow(const PlanningRequest& request, const Parameters& params,
                             const Eigen::Vector2d& origin,
                             const std::optional<Eigen::Vector2d>& from) {
  const auto& path = request.path;
  const std::size_t n = path.size();
  auto speedAt = [&](std::size_t i) {
    const double v = request.path_speeds.empty() ? params.nominal_speed : request.path_speeds[i];
    return std::clamp(v, kMinPathSpeed, params.max_speed);
  };
  const Eigen::Vector2d robot =
      from.value_or(Eigen::Vector2d(request.pose.x, request.pose.y)) - origin;

  // Closest point of the polyline to the robot.
  std::size_t best_seg = 0;
  double best_f = 0.0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d a = path[i] - origin;
    const Eigen::Vector2d d = path[i + 1] - path[i];
    const double len2 = d.squaredNorm();
    const double f = len2 > 0.0 ? std::clamp((robot - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    const double d2 = (a + f * d - robot).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best_seg = i;
      best_f = f;
    }
  }

  PathWindow w;
  auto push = [&w](const Eigen::Vector2d& p, double v) {
    if (!w.points.empty()) {
      const double ds = (p - w.points.back()).norm();
      if (ds < 1e-9) return;
      w.arc_length.push_back(w.arc_length.back() + ds);
    } else {
      w.arc_length.push_back(0.0);
    }
    w.points.push_back(p);
    w.speeds.push_back(v);
  };
  const Eigen::Vector2d a0 = path[best_seg] - origin;
  const Eigen::Vector2d a1 = path[best_seg + 1] - origin;
  push(a0 + best_f * (a1 - a0),
       speedAt(best_seg) + best_f * (speedAt(best_seg + 1) - speedAt(best_seg)));

  w.remaining_length = (a1 - w.points.front()).norm();
  for (std::size_t i = best_seg + 1; i + 1 < n; ++i)
    w.remaining_length += (path[i + 1] - path[i]).norm();

  for (std::size_t i = best_seg + 1; i < n; ++i) {
    const Eigen::Vector2d p = path[i] - origin;
    const double ds = (p - w.points.back()).norm();
    if (w.arc_length.back() + ds >= params.horizon) {
      const double f = ds > 0.0 ? (params.horizon - w.arc_length.back()) / ds : 0.0;
      const double v0 = w.speeds.back();
      push(w.points.back() + f * (p - w.points.back()), v0 + f * (speedAt(i) - v0));
      break;
    }
    push(p, speedAt(i));
  }
  w.reaches_path_end = w.remaining_length <= params.horizon + 1e-9;
  if (w.points.size() < 2) {  // projection on the path's last point: a degenerate window
    w.points.push_back(w.points.back());
    w.speeds.push_back(w.speeds.back());
    w.arc_length.push_back(w.arc_length.back());
  }
  return w;
}

std::optional<ReferenceTrajectory> buildReference(
    const PathWindow& window, const BoundaryState& start, const Parameters& params,
    const std::function<bool(const Eigen::Vector2d&)>& is_free) {
  const int p = params.spline_degree;
  const double dt = params.knot_interval;
  const double total = window.arc_length.back();
  const double braking = kBrakingFraction * params.max_acceleration;

  for (double s_end = total; s_end > 0.0; s_end -= kEndBackoff) {
    const bool stop_at_end = window.reaches_path_end && s_end >= total - 1e-9;
    auto speedAt = [&](double s) {
      double v = interpolate(window, s).speed;
      if (stop_at_end) v = std::min(v, std::sqrt(2.0 * braking * std::max(0.0, s_end - s)));
      return std::max(v, kMinPathSpeed);
    };

    // Timed samples along the path: t(s) = integral ds / v(s) (trapezoidal rule). Where the
    // robot is off the path the samples start at the robot and blend into the path (a fit to
    // samples starting on the path would have to jump sideways at once and overshoot past it, so
    // Phi_0 and its control points would lie on the far side of the path).
    const Eigen::Vector2d offset = start.position - window.points.front();
    const double rejoin =
        std::max(kMinRejoinLength, params.rejoin_length_per_offset * offset.norm());
    auto sampleAt = [&](double s) {
      const double weight = params.rejoin_blend ? rejoinWeight(s, rejoin) : 0.0;
      return Eigen::Vector2d(interpolate(window, s).position + weight * offset);
    };
    const int steps = std::max(4, static_cast<int>(std::ceil(s_end / kTargetSpacing)));
    std::vector<FitTarget> targets;
    targets.reserve(steps + 1);
    double t = 0.0;
    double v_prev = speedAt(0.0);
    targets.push_back({0.0, sampleAt(0.0)});
    for (int k = 1; k <= steps; ++k) {
      const double s = s_end * k / steps;
      const double v = speedAt(s);
      t += (s_end / steps) * 0.5 * (1.0 / v_prev + 1.0 / v);
      v_prev = v;
      targets.push_back({t, sampleAt(s)});
    }

    // Uniform knots: stretch the timing to a whole number of intervals.
    const int segments = std::max(p + 1, static_cast<int>(std::ceil(t / dt - 1e-9)));
    const double scale = segments * dt / t;
    for (FitTarget& target : targets) target.t *= scale;

    const PathPointAt at_end = interpolate(window, s_end);
    BoundaryState end;
    end.position = at_end.position;
    end.velocity = stop_at_end ? Eigen::Vector2d::Zero()
                               : Eigen::Vector2d(at_end.tangent * (speedAt(s_end) / scale));
    UniformBSpline spline = fitUniformBSpline(targets, segments + p, p, dt, start, end);

    bool end_free = true;
    const Eigen::Matrix2Xd& q = spline.controlPoints();
    for (int i = static_cast<int>(q.cols()) - p; i < q.cols(); ++i)
      end_free = end_free && is_free(q.col(i));
    if (end_free) return ReferenceTrajectory{std::move(spline), start, end, std::move(targets)};
  }
  return std::nullopt;
}

}  // namespace orchard_nav::planner
