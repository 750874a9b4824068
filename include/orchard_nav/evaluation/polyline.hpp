// The task path as a polyline and the projection of a position onto it (lateral deviation).
#pragma once

#include <cstddef>
#include <vector>

#include "orchard_nav/evaluation/trajectory.hpp"

namespace orchard_nav::evaluation {

/// Where a position lies relative to a polyline.
struct PathProjection {
  /// Signed lateral deviation [m]: the distance from the position to the nearest point of the
  /// polyline, positive when the position is to the LEFT of the path direction (REP 103, y
  /// left of x), i.e. sign of cross(t̂, p − foot) with t̂ the nearest segment's unit tangent.
  double lateral = 0.0;
  /// Arc length [m] from the first vertex to the nearest point (the station along the path).
  double station = 0.0;
  /// Direction [rad] of the nearest segment, atan2(t̂y, t̂x).
  double heading = 0.0;
  /// Index i of the nearest segment [p_i, p_{i+1}].
  std::size_t segment = 0;
  /// The nearest point of the polyline.
  Point2 foot;
};

/// A polyline of at least two distinct vertices (the task path, or the waypoints joined up).
/// Consecutive duplicate vertices are dropped on construction.
class Polyline {
 public:
  /// @throws std::invalid_argument when a vertex is not finite or fewer than two distinct
  /// vertices remain.
  explicit Polyline(std::vector<Point2> vertices);

  /// Projects (x, y) onto the nearest point of the polyline (clamped to the end points: past
  /// either end, the distance is to that end vertex). Ties go to the lower segment index.
  PathProjection project(double x, double y) const;

  const std::vector<Point2>& vertices() const { return vertices_; }
  /// Total length [m].
  double length() const { return cumulative_.back(); }

 private:
  std::vector<Point2> vertices_;
  std::vector<double> cumulative_;  // arc length at each vertex
};

}  // namespace orchard_nav::evaluation
