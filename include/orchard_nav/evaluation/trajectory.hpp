// A recorded robot trajectory (pose and twist samples) and the time operations the metrics need.
#pragma once

#include <cstddef>
#include <vector>

namespace orchard_nav::evaluation {

/// A point in the plane, metres (frame `odom`).
struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

/// One recorded sample: time t [s], position (x, y) [m], heading theta [rad], forward speed v
/// [m/s] and yaw rate omega [rad/s] (from /odom's twist, or the commanded twist).
struct TrajectorySample {
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  double v = 0.0;
  double omega = 0.0;
};

/// Samples in strictly increasing time.
using Trajectory = std::vector<TrajectorySample>;

/// Smooth-Planner's logging period ("Smooth-Planner: a robust gradient-based local trajectory
/// planning method for non-holonomic orchard robots", Results: "recorded at 0.2 s intervals").
inline constexpr double kPaperLogPeriod = 0.2;

/// @throws std::invalid_argument (message starts with `what`) unless the trajectory has at
/// least `min_samples` samples, all finite, with strictly increasing t.
void validateTrajectory(const Trajectory& trajectory, const char* what,
                        std::size_t min_samples = 2);

/// The sample at time t by linear interpolation of x, y, v, omega and of theta along the
/// shorter arc (wrapped to (-pi, pi]). @pre t within [front().t, back().t].
TrajectorySample interpolateAt(const Trajectory& trajectory, double t);

/// Resamples at t_k = t_0 + k·period for every t_k <= t_end (the paper's 0.2 s log), by
/// interpolateAt(). @throws std::invalid_argument for period <= 0 or a bad trajectory.
Trajectory resampleUniform(const Trajectory& trajectory, double period = kPaperLogPeriod);

/// Arc length of the polyline through the sample positions between times t_begin and t_end
/// (end points interpolated): Σ ‖p_{k+1} − p_k‖. @pre t_begin <= t_end, both within the
/// trajectory's time span.
double arcLengthBetween(const Trajectory& trajectory, double t_begin, double t_end);

/// Arc length of the whole trajectory.
double arcLength(const Trajectory& trajectory);

}  // namespace orchard_nav::evaluation
