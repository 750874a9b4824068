#include "orchard_nav/planner/trajectory_output.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orchard_nav::planner {

std::vector<TrajectorySample> sampleTrajectory(const UniformBSpline& curve,
                                               const Eigen::Vector2d& origin, double start_time,
                                               double spacing, double initial_heading) {
  const std::vector<double> times = curve.timesByArcLength(spacing);
  std::vector<TrajectorySample> out;
  out.reserve(times.size());
  double heading = initial_heading;
  for (double t : times) {
    Eigen::Vector2d p, v;
    curve.positionAndVelocity(t, &p, &v);
    p += origin;
    const double speed = v.norm();
    if (speed > 1e-6) heading = std::atan2(v.y(), v.x());
    out.push_back({p.x(), p.y(), heading, start_time + t, speed});
  }
  return out;
}

std::vector<TrajectorySample> brakeToStopAt(const std::vector<TrajectorySample>& samples,
                                            double stop_distance, double deceleration) {
  if (samples.empty() || !(stop_distance >= 0.0) || !(deceleration > 0.0)) {
    throw std::invalid_argument(
        "brakeToStopAt: needs samples, stop_distance >= 0 and deceleration > 0");
  }
  constexpr double kMinMeanSpeed = 0.01;
  std::vector<TrajectorySample> out{samples.front()};
  auto speedAt = [&](double s, double v) {
    return std::min(v, std::sqrt(2.0 * deceleration * std::max(0.0, stop_distance - s)));
  };
  out.front().v = speedAt(0.0, samples.front().v);
  double s = 0.0;
  for (std::size_t k = 1; k < samples.size() && s < stop_distance; ++k) {
    const TrajectorySample& a = samples[k - 1];
    TrajectorySample b = samples[k];
    const double ds = std::hypot(b.x - a.x, b.y - a.y);
    if (s + ds >= stop_distance) {  // the stop falls inside this step: end there
      const double f = ds > 0.0 ? (stop_distance - s) / ds : 0.0;
      b.x = a.x + f * (b.x - a.x);
      b.y = a.y + f * (b.y - a.y);
      b.v = 0.0;
      const double step = stop_distance - s;
      b.t = out.back().t + step / std::max(0.5 * out.back().v, kMinMeanSpeed);
      out.push_back(b);
      return out;
    }
    s += ds;
    b.v = speedAt(s, b.v);
    b.t = out.back().t + ds / std::max(0.5 * (out.back().v + b.v), kMinMeanSpeed);
    out.push_back(b);
  }
  out.back().v = 0.0;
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
