#include "orchard_nav/evaluation/waypoint_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "orchard_nav/evaluation/path_errors.hpp"

namespace orchard_nav::evaluation {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Index of max |x| over the finite entries, values.size() when there are none.
std::size_t argMaxAbsFinite(const std::vector<double>& values) {
  std::size_t best = values.size();
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (std::isfinite(values[k]) &&
        (best == values.size() || std::abs(values[k]) > std::abs(values[best]))) {
      best = k;
    }
  }
  return best;
}

double maxAbsFinite(const std::vector<double>& values) {
  const std::size_t k = argMaxAbsFinite(values);
  return k < values.size() ? std::abs(values[k]) : kNaN;
}

double closestApproach(const Trajectory& trajectory, const Point2& w, ClosestApproach how) {
  double best = std::numeric_limits<double>::infinity();
  if (how == ClosestApproach::kSegments && trajectory.size() >= 2) {
    for (std::size_t k = 0; k + 1 < trajectory.size(); ++k) {
      const auto& a = trajectory[k];
      const auto& b = trajectory[k + 1];
      best = std::min(best, pointToSegmentDistance(w, {a.x, a.y}, {b.x, b.y}));
    }
    return best;
  }
  for (const auto& s : trajectory) best = std::min(best, std::hypot(s.x - w.x, s.y - w.y));
  return best;
}

}  // namespace

double pointToSegmentDistance(const Point2& point, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double length_sq = dx * dx + dy * dy;
  double u = 0.0;
  if (length_sq > 0.0) {
    u = std::clamp(((point.x - a.x) * dx + (point.y - a.y) * dy) / length_sq, 0.0, 1.0);
  }
  return std::hypot(point.x - (a.x + u * dx), point.y - (a.y + u * dy));
}

void WaypointMetricsParameters::validate() const {
  if (!(curvature_min_speed > 0.0) || !std::isfinite(curvature_min_speed)) {
    throw std::invalid_argument("WaypointMetricsParameters.curvature_min_speed: expected > 0 m/s");
  }
  if (!(curvature_min_chord > 0.0) || !std::isfinite(curvature_min_chord)) {
    throw std::invalid_argument("WaypointMetricsParameters.curvature_min_chord: expected > 0 m");
  }
}

WaypointMetrics computeWaypointMetrics(const Trajectory& trajectory,
                                       const std::vector<Point2>& waypoints,
                                       const WaypointMetricsParameters& parameters) {
  parameters.validate();
  validateTrajectory(trajectory, "computeWaypointMetrics", 1);
  if (waypoints.empty()) throw std::invalid_argument("computeWaypointMetrics: no waypoints");
  WaypointMetrics m;
  double sum = 0.0, sum_sq = 0.0;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const Point2& w = waypoints[i];
    if (!std::isfinite(w.x) || !std::isfinite(w.y)) {
      throw std::invalid_argument("computeWaypointMetrics: waypoint " + std::to_string(i) +
                                  " is not finite");
    }
    const double best = closestApproach(trajectory, w, parameters.closest_approach);
    m.errors.push_back(best);
    sum += best;
    sum_sq += best * best;
    if (best > m.max) {
      m.max = best;
      m.worst_waypoint = i;
    }
  }
  const double n = static_cast<double>(waypoints.size());
  m.mae = sum / n;
  m.rmse = std::sqrt(sum_sq / n);

  std::vector<double> twist;
  twist.reserve(trajectory.size());
  for (const auto& s : trajectory)
    twist.push_back(twistCurvature(s, parameters.curvature_min_speed));
  m.kappa_max_twist = maxAbsFinite(twist);
  const std::vector<double> geometric =
      geometricCurvature(trajectory, parameters.curvature_min_chord);
  const std::size_t peak = argMaxAbsFinite(geometric);
  if (peak < geometric.size()) {
    m.kappa_max_geometric = std::abs(geometric[peak]);
    m.kappa_peak_time = trajectory[peak].t - trajectory.front().t;
    m.kappa_peak_position = {trajectory[peak].x, trajectory[peak].y};
  } else {
    m.kappa_max_geometric = m.kappa_peak_time = kNaN;
    m.kappa_peak_position = {kNaN, kNaN};
  }
  return m;
}

WaypointTrialEvaluation evaluateWaypointTrial(const Trajectory& full_rate,
                                              const std::vector<Point2>& waypoints,
                                              const WaypointMetricsParameters& parameters,
                                              double log_period) {
  WaypointMetricsParameters samples = parameters;
  samples.closest_approach = ClosestApproach::kSamples;
  WaypointMetricsParameters segments = parameters;
  segments.closest_approach = ClosestApproach::kSegments;
  WaypointTrialEvaluation e;
  e.continuous = computeWaypointMetrics(full_rate, waypoints, segments);
  e.full_rate = computeWaypointMetrics(full_rate, waypoints, samples);
  e.logged = computeWaypointMetrics(resampleUniform(full_rate, log_period), waypoints, samples);
  return e;
}

}  // namespace orchard_nav::evaluation
