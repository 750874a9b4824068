#include "orchard_nav/controller/plan_waypoints.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace orchard_nav::controller {
namespace {

/// A waypoint every stretch keeps: a stop of the dense mission (its index) or the kept point.
struct Split {
  double station;
  std::size_t index;  ///< dense index, or kNotDense for the kept point
};
constexpr std::size_t kNotDense = static_cast<std::size_t>(-1);

}  // namespace

Mission waypointsAlongArcLength(const Mission& dense, double spacing,
                                const std::optional<Vec2>& keep, double keep_tolerance) {
  if (!std::isfinite(spacing) || spacing <= 0.0) {
    throw std::invalid_argument("waypointsAlongArcLength: spacing must be finite and > 0, got " +
                                std::to_string(spacing));
  }
  const std::size_t n = dense.size();
  if (n < 2) return dense;
  std::vector<double> arc(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    arc[i] = arc[i - 1] + std::hypot(dense[i].pose.x - dense[i - 1].pose.x,
                                     dense[i].pose.y - dense[i - 1].pose.y);
  }
  // The waypoint of the dense polyline at `station` (on the segment ending at or after it).
  auto at = [&](double station, std::size_t& segment) {
    while (segment + 2 < n && arc[segment + 1] < station) ++segment;
    const Waypoint& a = dense[segment];
    const Waypoint& b = dense[segment + 1];
    const double ds = arc[segment + 1] - arc[segment];
    const double u = ds > 0.0 ? std::clamp((station - arc[segment]) / ds, 0.0, 1.0) : 0.0;
    Waypoint w;
    w.pose = {a.pose.x + u * (b.pose.x - a.pose.x), a.pose.y + u * (b.pose.y - a.pose.y),
              std::atan2(b.pose.y - a.pose.y, b.pose.x - a.pose.x)};
    // The speed of a dense waypoint is that of the segment ending at it; a single segment from
    // a stop to a stop has none (0 would be a pause: the caller inserts nothing there).
    w.speed = b.speed > 0.0 ? b.speed : a.speed;
    return w;
  };

  std::vector<Split> splits{{0.0, 0}};
  for (std::size_t i = 1; i < n; ++i) {
    if (i + 1 == n || dense[i].speed == 0.0) splits.push_back({arc[i], i});
  }
  if (keep) {
    const Route route(dense, 1.0, 1.0);
    const PolylineProjection p = route.project(*keep, 0, n - 1, arc.back());
    const bool on_plan = p.distance <= keep_tolerance;
    const bool inside = p.arc > 1e-6 && p.arc < arc.back() - 1e-6;
    const bool apart = std::none_of(splits.begin(), splits.end(), [&](const Split& s) {
      return std::abs(s.station - p.arc) < 1e-6;
    });
    if (on_plan && inside && apart) {
      splits.push_back({p.arc, kNotDense});
      std::sort(splits.begin(), splits.end(),
                [](const Split& a, const Split& b) { return a.station < b.station; });
    }
  }

  std::vector<Waypoint> out{dense[0]};
  std::size_t segment = 0;
  for (std::size_t k = 1; k < splits.size(); ++k) {
    const double from = splits[k - 1].station;
    const double length = splits[k].station - from;
    // A length that is a whole number of spacings (up to the rounding of the summed segments)
    // gets exactly that many steps.
    const double interior = std::max(std::ceil(length / spacing - 1e-9) - 1.0, 0.0);
    const auto count = static_cast<std::size_t>(interior);
    for (std::size_t j = 1; j <= count; ++j) {
      const Waypoint w = at(from + length * static_cast<double>(j) / (interior + 1.0), segment);
      if (w.speed == 0.0) break;
      out.push_back(w);
    }
    if (splits[k].index != kNotDense) {
      out.push_back(dense[splits[k].index]);
    } else {
      const Waypoint w = at(splits[k].station, segment);
      if (w.speed > 0.0) out.push_back(w);
    }
  }
  return Mission(std::move(out));
}

}  // namespace orchard_nav::controller
