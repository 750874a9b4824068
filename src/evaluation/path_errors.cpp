#include "orchard_nav/evaluation/path_errors.hpp"

#include <cmath>
#include <limits>

#include "orchard_nav/geometry/pose2d.hpp"

namespace orchard_nav::evaluation {

std::vector<PathErrorSample> pathErrors(const Trajectory& trajectory, const Polyline& path) {
  std::vector<PathErrorSample> out;
  out.reserve(trajectory.size());
  for (const auto& s : trajectory) {
    const PathProjection p = path.project(s.x, s.y);
    out.push_back({s.t, p.lateral, wrapAngle(s.theta - p.heading), p.heading, p.station});
  }
  return out;
}

double twistCurvature(const TrajectorySample& sample, double min_speed) {
  if (std::abs(sample.v) < min_speed) return std::numeric_limits<double>::quiet_NaN();
  return sample.omega / sample.v;
}

double mengerCurvature(const Point2& a, const Point2& b, const Point2& c, double min_chord) {
  const double ab = std::hypot(b.x - a.x, b.y - a.y);
  const double bc = std::hypot(c.x - b.x, c.y - b.y);
  const double ca = std::hypot(a.x - c.x, a.y - c.y);
  if (ab < min_chord || bc < min_chord || ca <= 0.0) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
  return 2.0 * cross / (ab * bc * ca);
}

std::vector<double> geometricCurvature(const Trajectory& trajectory, double min_chord) {
  const std::size_t n = trajectory.size();
  std::vector<double> k(n, std::numeric_limits<double>::quiet_NaN());
  auto far = [&](std::size_t a, std::size_t b) {
    return std::hypot(trajectory[a].x - trajectory[b].x, trajectory[a].y - trajectory[b].y) >=
           min_chord;
  };
  for (std::size_t c = 1; c + 1 < n; ++c) {
    std::size_t i = c;
    while (i > 0 && !far(--i, c)) {
    }
    std::size_t j = c;
    while (j + 1 < n && !far(++j, c)) {
    }
    if (!far(i, c) || !far(j, c)) continue;
    const auto& a = trajectory[i];
    const auto& b = trajectory[c];
    const auto& d = trajectory[j];
    k[c] = mengerCurvature({a.x, a.y}, {b.x, b.y}, {d.x, d.y}, min_chord);
  }
  return k;
}

}  // namespace orchard_nav::evaluation
