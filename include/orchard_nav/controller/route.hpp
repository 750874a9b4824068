// A Mission prepared for driving: the per-waypoint quantities the controller needs every cycle,
// precomputed once so that update() costs the same whatever the number of waypoints.
#pragma once

#include <cstddef>
#include <vector>

#include "orchard_nav/controller/mission.hpp"

namespace orchard_nav::controller {

/// A point or direction in the plane [m].
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

/// The closest point of a polyline stretch to a query point.
struct PolylineProjection {
  std::size_t segment = 0;  ///< segment j joins W_j and W_{j+1}; = end index if none searched
  double t = 0.0;           ///< position on the segment, 0 at W_j, 1 at W_{j+1}
  Vec2 point;               ///< the closest point itself
  double arc = 0.0;         ///< arc length of `point` from W_0 [m]
  double distance = 0.0;    ///< distance from the query point [m]
};

/// Mission plus cumulative arc length, path tangents, stop indices and approach speeds.
class Route {
 public:
  /// @param v_nom     speed to approach a pause waypoint whose predecessor is also a pause
  /// @param max_speed every approach speed is capped to this
  /// @throws std::invalid_argument unless 0 < v_nom <= max_speed (both finite).
  Route(Mission mission, double v_nom, double max_speed);

  const Mission& mission() const { return mission_; }
  std::size_t size() const { return mission_.size(); }
  Vec2 position(std::size_t i) const { return {mission_[i].pose.x, mission_[i].pose.y}; }

  /// Arc length from W_0 to W_i along the polyline [m].
  double arcLength(std::size_t i) const { return arc_[i]; }

  /// Whether the robot must stop at W_i: a pause (speed 0) or the last waypoint.
  bool isStop(std::size_t i) const { return next_stop_[i] == i; }

  /// The first stop at or after W_i.
  std::size_t nextStop(std::size_t i) const { return next_stop_[i]; }

  /// Path length from W_i to nextStop(i) [m].
  double remainingToStop(std::size_t i) const { return arc_[next_stop_[i]] - arc_[i]; }

  /// Unit path tangent at W_i: the normalised sum of the unit directions of the incoming and
  /// outgoing segments (their bisector); the single segment's direction at either end; the
  /// outgoing direction at a full reversal; the waypoint heading for a one-point mission.
  Vec2 tangent(std::size_t i) const { return tangent_[i]; }

  /// Speed used while driving towards W_i [m/s]: v_i if v_i > 0; for a pause waypoint, the
  /// speed of its predecessor if that is > 0, else v_nom; capped to max_speed.
  double approachSpeed(std::size_t i) const { return approach_speed_[i]; }

  /// Closest point to (x, y) on segments first_segment .. end_index - 1 whose start lies no
  /// further than `max_arc` along the route; ties go to the later segment. If no segment is
  /// searched (first_segment >= end_index) the result is W_end_index itself.
  /// @pre end_index < size().
  PolylineProjection project(Vec2 query, std::size_t first_segment, std::size_t end_index,
                             double max_arc) const;

  /// Pure Pursuit goal point: walking the polyline from `from` towards W_end_index, the first
  /// point at distance `lookahead` from `center` (the intersection of the lookahead circle with
  /// the path); `from.point` itself if that is already outside the circle; W_end_index if the
  /// path ends inside it. @pre end_index < size(), lookahead > 0.
  Vec2 lookaheadPoint(const PolylineProjection& from, std::size_t end_index, Vec2 center,
                      double lookahead) const;

  /// Index of the first waypoint ahead of (x, y) along the whole route: the end of the nearest
  /// segment (ties to the later one), or 0 if the nearest point is W_0 itself.
  std::size_t firstWaypointAhead(Vec2 query) const;

 private:
  Mission mission_;
  std::vector<double> arc_;
  std::vector<std::size_t> next_stop_;
  std::vector<Vec2> tangent_;
  std::vector<double> approach_speed_;
};

}  // namespace orchard_nav::controller
