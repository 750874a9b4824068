#include "orchard_nav/evaluation/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "orchard_nav/geometry/pose2d.hpp"

namespace orchard_nav::evaluation {

void validateTrajectory(const Trajectory& trajectory, const char* what, std::size_t min_samples) {
  if (trajectory.size() < min_samples) {
    throw std::invalid_argument(std::string(what) + ": expected at least " +
                                std::to_string(min_samples) + " samples, got " +
                                std::to_string(trajectory.size()));
  }
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    const auto& s = trajectory[k];
    if (!std::isfinite(s.t) || !std::isfinite(s.x) || !std::isfinite(s.y) ||
        !std::isfinite(s.theta) || !std::isfinite(s.v) || !std::isfinite(s.omega)) {
      throw std::invalid_argument(std::string(what) + ": sample " + std::to_string(k) +
                                  " has a non-finite value");
    }
    if (k > 0 && !(s.t > trajectory[k - 1].t)) {
      throw std::invalid_argument(std::string(what) + ": time must increase strictly, sample " +
                                  std::to_string(k) + " has t = " + std::to_string(s.t));
    }
  }
}

namespace {

// Index k with samples[k].t <= t <= samples[k+1].t.
std::size_t segmentAt(const Trajectory& trajectory, double t) {
  const auto it = std::upper_bound(trajectory.begin(), trajectory.end(), t,
                                   [](double value, const auto& s) { return value < s.t; });
  const auto k = static_cast<std::size_t>(std::distance(trajectory.begin(), it));
  if (k == 0) return 0;
  return std::min(k - 1, trajectory.size() - 2);
}

}  // namespace

TrajectorySample interpolateAt(const Trajectory& trajectory, double t) {
  if (trajectory.size() == 1) return trajectory.front();
  const std::size_t k = segmentAt(trajectory, t);
  const auto& a = trajectory[k];
  const auto& b = trajectory[k + 1];
  const double u = std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
  TrajectorySample s;
  s.t = t;
  s.x = a.x + u * (b.x - a.x);
  s.y = a.y + u * (b.y - a.y);
  s.theta = wrapAngle(a.theta + u * wrapAngle(b.theta - a.theta));
  s.v = a.v + u * (b.v - a.v);
  s.omega = a.omega + u * (b.omega - a.omega);
  return s;
}

Trajectory resampleUniform(const Trajectory& trajectory, double period) {
  if (!(period > 0.0) || !std::isfinite(period)) {
    throw std::invalid_argument("resampleUniform: period must be > 0 s, got " +
                                std::to_string(period));
  }
  validateTrajectory(trajectory, "resampleUniform", 1);
  const double t0 = trajectory.front().t;
  const double span = trajectory.back().t - t0;
  // A tolerance of 1e-9 s keeps the last sample when the span is a multiple of the period.
  const auto n = static_cast<std::size_t>(std::floor(span / period + 1e-9)) + 1;
  Trajectory out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    out.push_back(interpolateAt(
        trajectory, std::min(t0 + period * static_cast<double>(k), trajectory.back().t)));
  }
  return out;
}

double arcLengthBetween(const Trajectory& trajectory, double t_begin, double t_end) {
  if (trajectory.size() < 2 || !(t_end > t_begin)) return 0.0;
  const auto a = interpolateAt(trajectory, t_begin);
  const auto b = interpolateAt(trajectory, t_end);
  double length = 0.0;
  double px = a.x, py = a.y;
  for (const auto& s : trajectory) {
    if (s.t <= t_begin || s.t >= t_end) continue;
    length += std::hypot(s.x - px, s.y - py);
    px = s.x;
    py = s.y;
  }
  return length + std::hypot(b.x - px, b.y - py);
}

double arcLength(const Trajectory& trajectory) {
  if (trajectory.size() < 2) return 0.0;
  return arcLengthBetween(trajectory, trajectory.front().t, trajectory.back().t);
}

}  // namespace orchard_nav::evaluation
