#include "orchard_nav/planner/trajectory_output.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orchard_nav::planner {

std::vector<TrajectorySample> sampleTrajectory(const UniformBSpline& curve,
                                               const Eigen::Vector2d& origin, double start_time,
                                               double spacing, double initial_heading) {
  std::vector<TrajectorySample> out;
  double heading = initial_heading;
  for (double t : curve.timesByArcLength(spacing)) {
    const Eigen::Vector2d p = curve.value(t) + origin;
    const Eigen::Vector2d v = curve.derivative(t, 1);
    const double speed = v.norm();
    if (speed > 1e-6) heading = std::atan2(v.y(), v.x());
    out.push_back({p.x(), p.y(), heading, start_time + t, speed});
  }
  return out;
}

std::vector<TrajectorySample> stoppingTrajectory(const Pose2D& pose, double speed,
                                                 double deceleration, double spacing,
                                                 double start_time) {
  if (!(deceleration > 0.0) || !(spacing > 0.0)) {
    throw std::invalid_argument("stoppingTrajectory: deceleration and spacing must be > 0");
  }
  const double v0 = std::isfinite(speed) ? std::max(0.0, speed) : 0.0;
  const double distance = v0 * v0 / (2.0 * deceleration);
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  std::vector<TrajectorySample> out;
  const int n = static_cast<int>(std::floor(distance / spacing));
  for (int k = 0; k <= n + 1; ++k) {
    const double d = std::min(k * spacing, distance);
    const double v = std::sqrt(std::max(0.0, v0 * v0 - 2.0 * deceleration * d));
    out.push_back(
        {pose.x + d * c, pose.y + d * s, pose.theta, start_time + (v0 - v) / deceleration, v});
    if (d >= distance) break;
  }
  return out;
}

}  // namespace orchard_nav::planner
