#include "orchard_nav/evaluation/waypoint_metrics.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "orchard_nav/evaluation/path_errors.hpp"

namespace orchard_nav::evaluation {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// max |x| over the finite entries, NaN when there are none.
double maxAbsFinite(const std::vector<double>& values) {
  double m = kNaN;
  for (double v : values) {
    if (std::isfinite(v) && !(std::abs(v) <= m)) m = std::abs(v);
  }
  return m;
}

}  // namespace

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
    double best = std::numeric_limits<double>::infinity();
    for (const auto& s : trajectory) best = std::min(best, std::hypot(s.x - w.x, s.y - w.y));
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
  m.kappa_max_geometric =
      maxAbsFinite(geometricCurvature(trajectory, parameters.curvature_min_chord));
  return m;
}

WaypointTrialEvaluation evaluateWaypointTrial(const Trajectory& full_rate,
                                              const std::vector<Point2>& waypoints,
                                              const WaypointMetricsParameters& parameters,
                                              double log_period) {
  WaypointTrialEvaluation e;
  e.full_rate = computeWaypointMetrics(full_rate, waypoints, parameters);
  e.logged = computeWaypointMetrics(resampleUniform(full_rate, log_period), waypoints, parameters);
  return e;
}

}  // namespace orchard_nav::evaluation
