#include "orchard_nav/controller/plan_waypoints.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace orchard_nav::controller {

Mission waypointsAlongArcLength(const Mission& dense, double spacing) {
  if (!std::isfinite(spacing) || spacing <= 0.0) {
    throw std::invalid_argument("waypointsAlongArcLength: spacing must be finite and > 0, got " +
                                std::to_string(spacing));
  }
  const std::size_t n = dense.size();
  if (n < 3) return dense;
  std::vector<double> arc(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    arc[i] = arc[i - 1] + std::hypot(dense[i].pose.x - dense[i - 1].pose.x,
                                     dense[i].pose.y - dense[i - 1].pose.y);
  }
  std::vector<Waypoint> out{dense[0]};
  std::size_t from = 0;
  for (std::size_t to = 1; to < n; ++to) {
    if (to + 1 < n && dense[to].speed != 0.0) continue;  // not a stop
    const double length = arc[to] - arc[from];
    // A length that is a whole number of spacings (up to the rounding of the summed segments)
    // gets exactly that many steps.
    const double interior = std::max(std::ceil(length / spacing - 1e-9) - 1.0, 0.0);
    const auto count = static_cast<std::size_t>(interior);
    std::size_t segment = from;  // dense segment [segment, segment + 1] holding the station
    for (std::size_t k = 1; k <= count; ++k) {
      const double station = arc[from] + length * static_cast<double>(k) / (interior + 1.0);
      while (segment + 1 < to && arc[segment + 1] < station) ++segment;
      const Waypoint& a = dense[segment];
      const Waypoint& b = dense[segment + 1];
      const double ds = arc[segment + 1] - arc[segment];
      const double u = ds > 0.0 ? std::clamp((station - arc[segment]) / ds, 0.0, 1.0) : 0.0;
      Waypoint w;
      w.pose = {a.pose.x + u * (b.pose.x - a.pose.x), a.pose.y + u * (b.pose.y - a.pose.y),
                std::atan2(b.pose.y - a.pose.y, b.pose.x - a.pose.x)};
      // The speed of a dense waypoint is that of the segment ending at it; a single segment
      // from a stop to a stop has none, and gets no interior waypoints (0 would be a pause).
      w.speed = b.speed > 0.0 ? b.speed : a.speed;
      if (w.speed == 0.0) break;
      out.push_back(w);
    }
    out.push_back(dense[to]);
    from = to;
  }
  return Mission(std::move(out));
}

}  // namespace orchard_nav::controller
