#include "orchard_nav/evaluation/avoidance_span.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace orchard_nav::evaluation {
namespace {

struct StationInterval {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  void add(const Polyline& path, double x, double y) {
    const double s = path.project(x, y).station;
    low = std::min(low, s);
    high = std::max(high, s);
  }
  double distanceTo(double s) const { return s < low ? low - s : (s > high ? s - high : 0.0); }
};

StationInterval stationsOf(const Polyline& path, const OrientedBox& b) {
  StationInterval out;
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  for (double u : {-0.5, 0.5}) {
    for (double v : {-0.5, 0.5}) {
      out.add(path, b.x + u * b.length * c - v * b.width * s,
              b.y + u * b.length * s + v * b.width * c);
    }
  }
  return out;
}

StationInterval stationsOf(const Polyline& path, const Circle& circle) {
  StationInterval out;
  const double centre = path.project(circle.x, circle.y).station;
  out.low = centre - circle.radius;
  out.high = centre + circle.radius;
  return out;
}

}  // namespace

AvoidanceSpan avoidanceSpan(const Trajectory& trajectory, const Polyline& task_path,
                            const Obstacles& obstacles, double start_time, double peak_time,
                            double end_time) {
  AvoidanceSpan span;
  auto stationAt = [&](double t) {
    const TrajectorySample p = interpolateAt(trajectory, t);
    return task_path.project(p.x, p.y).station;
  };
  span.start_station = stationAt(start_time);
  span.peak_station = stationAt(peak_time);
  span.end_station = stationAt(end_time);

  double best = std::numeric_limits<double>::infinity();
  auto consider = [&](const StationInterval& interval, const std::string& name) {
    const double d = interval.distanceTo(span.peak_station);
    if (d < best) {
      best = d;
      span.obstacle = name;
      span.obstacle_far_station = interval.high;
    }
  };
  for (std::size_t i = 0; i < obstacles.boxes.size(); ++i) {
    consider(stationsOf(task_path, obstacles.boxes[i]), "box " + std::to_string(i));
  }
  for (std::size_t i = 0; i < obstacles.circles.size(); ++i) {
    consider(stationsOf(task_path, obstacles.circles[i]), "circle " + std::to_string(i));
  }
  if (span.obstacle.empty()) return span;

  // The first crossing of the far station after the start, interpolated between samples.
  double previous_t = start_time;
  double previous_s = span.start_station;
  if (previous_s >= span.obstacle_far_station) {
    span.clear_time = start_time;
  } else {
    for (const TrajectorySample& p : trajectory) {
      if (p.t <= start_time) continue;
      if (p.t > end_time) break;
      const double s = task_path.project(p.x, p.y).station;
      if (s >= span.obstacle_far_station) {
        const double u = (span.obstacle_far_station - previous_s) / (s - previous_s);
        span.clear_time = previous_t + u * (p.t - previous_t);
        break;
      }
      previous_t = p.t;
      previous_s = s;
    }
  }
  if (std::isnan(span.clear_time)) return span;
  span.clear_station = stationAt(span.clear_time);
  span.paper_duration = span.clear_time - start_time;
  span.paper_path_length = arcLengthBetween(trajectory, start_time, span.clear_time);
  span.return_duration = end_time - span.clear_time;
  span.return_path_length = arcLengthBetween(trajectory, span.clear_time, end_time);
  return span;
}

}  // namespace orchard_nav::evaluation
