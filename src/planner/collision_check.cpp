#include "orchard_nav/planner/collision_check.hpp"

#include <algorithm>
#include <stdexcept>

namespace orchard_nav::planner {

std::optional<double> firstCollisionTime(const UniformBSpline& curve,
                                         const ObstacleIndex& obstacles, double safe_distance,
                                         double min_step, double escape_distance) {
  if (escape_distance < 0.0) escape_distance = safe_distance;
  if (!(safe_distance >= 0.0) || !(min_step > 0.0) || !(escape_distance <= safe_distance)) {
    throw std::invalid_argument(
        "firstCollisionTime: safe_distance >= 0, min_step > 0 and escape_distance <= "
        "safe_distance");
  }
  if (obstacles.empty()) return std::nullopt;
  const double v_bound = curve.speedBound();
  const double total = curve.duration();
  double bound = escape_distance;
  // Out once farther than both d_safe and the start: d_safe from there on.
  const double out_level =
      std::max(safe_distance, obstacles.nearestDistance(curve.value(0.0))) + min_step;
  double t = 0.0;
  while (true) {
    const double d = obstacles.nearestDistance(curve.value(t));
    if (d >= out_level) bound = safe_distance;
    if (d < bound + min_step) return t;
    if (t >= total || v_bound <= 0.0) return std::nullopt;
    t = std::min(total, t + (d - bound) / v_bound);
  }
}

}  // namespace orchard_nav::planner
