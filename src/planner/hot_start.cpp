#include "orchard_nav/planner/hot_start.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orchard_nav::planner {

UniformBSpline shiftPreviousSolution(const UniformBSpline& previous, double elapsed,
                                     const Eigen::Vector2d& offset,
                                     const ReferenceTrajectory& reference) {
  if (!(elapsed >= 0.0) || !(elapsed < previous.duration()) || !offset.allFinite()) {
    throw std::invalid_argument("shiftPreviousSolution: elapsed outside the previous trajectory");
  }
  const UniformBSpline& ref = reference.spline;
  const double dt = ref.knotInterval();
  const double step = 0.25 * dt;
  const double total = ref.duration();
  const double overlap = previous.duration() - elapsed;
  std::vector<FitTarget> targets;
  const int n = static_cast<int>(std::ceil(total / step));
  targets.reserve(n + 1);
  for (int k = 0; k <= n; ++k) {
    const double tau = std::min(total, k * step);
    const Eigen::Vector2d p =
        tau <= overlap ? Eigen::Vector2d(previous.value(elapsed + tau) - offset) : ref.value(tau);
    targets.push_back({tau, p});
  }
  return fitUniformBSpline(targets, ref.numControlPoints(), ref.degree(), dt, reference.start,
                           reference.end);
}

}  // namespace orchard_nav::planner
