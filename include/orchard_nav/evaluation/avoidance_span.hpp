// The two spans of an avoidance manoeuvre. "Smooth-Planner: a robust gradient-based local
// trajectory planning method for non-holonomic orchard robots" (Fig. 6) has the robot start the
// manoeuvre near x = 4.35 m and complete it near x = 8.32 m, where it "clears the obstacle",
// with a slight overshoot after it; its Table 1 path length, 4.12 m, fits that single leg. The
// full excursion (|e| above the threshold, start to end, AvoidanceMetrics::avoidance_*) also
// holds the return to the path.
#pragma once

#include <limits>

#include "orchard_nav/evaluation/clearance.hpp"
#include "orchard_nav/evaluation/polyline.hpp"
#include "orchard_nav/evaluation/trajectory.hpp"

namespace orchard_nav::evaluation {

/// Stations (arc length along the task path [m]; x on the straight row) and the paper's span.
struct AvoidanceSpan {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  /// Stations of the robot at the start of the manoeuvre, at the peak |e|, when the obstacle
  /// is cleared, and at the end of the full excursion. NaN without a manoeuvre.
  double start_station = kNaN;
  double peak_station = kNaN;
  double clear_station = kNaN;
  double end_station = kNaN;
  /// The avoided obstacle (the box or circle, trunks excluded, whose station interval is
  /// nearest the peak) and its far end: the largest station of its outline [m].
  std::string obstacle;
  double obstacle_far_station = kNaN;
  /// Cleared: the first time after the start at which the robot's centre passes the obstacle's
  /// far end (station >= obstacle_far_station) [s]; NaN if it never does within the excursion.
  double clear_time = kNaN;
  /// The paper's span, start -> cleared: duration [s] and executed arc length [m].
  double paper_duration = kNaN;
  double paper_path_length = kNaN;
  /// The return leg, cleared -> end of the excursion: duration [s] and arc length [m].
  double return_duration = kNaN;
  double return_path_length = kNaN;
};

/// The span of the manoeuvre running from `start_time` to `end_time` with its peak |e| at
/// `peak_time` (AvoidanceMetrics). @pre start_time <= peak_time <= end_time within the
/// trajectory's time range; returns the NaN defaults when the scene has no box or circle.
AvoidanceSpan avoidanceSpan(const Trajectory& trajectory, const Polyline& task_path,
                            const Obstacles& obstacles, double start_time, double peak_time,
                            double end_time);

}  // namespace orchard_nav::evaluation
