// A mission: an ordered list of waypoints (x, y, theta) with one speed each ("Curvature-Constrained
// Motion Planning Method for Differential-Drive Mobile Robot Platforms", sec. 2.3; "the paper"
// below). A Mission object is always valid; every way of building one validates and throws
// std::invalid_argument with the offending index on bad input.
#pragma once

#include <cstddef>
#include <vector>

#include "orchard_nav/geometry/pose2d.hpp"

namespace orchard_nav::controller {

/// One waypoint: a pose and the speed to drive near it [m/s]; speed 0 means "pause here".
struct Waypoint {
  Pose2D pose;
  double speed = 0.0;
};

/// Two consecutive waypoints closer than this [m] are duplicates (rejected by Mission, merged
/// by missionFromTimedPath).
inline constexpr double kDuplicateTolerance = 1e-6;

/// Upper bound on the number of waypoints in a mission (guards resampling of huge inputs).
inline constexpr std::size_t kMaxWaypoints = 100000;

/// A validated, non-empty waypoint list.
///
/// Invariants: 1 <= size() <= kMaxWaypoints; every coordinate and speed finite; every speed
/// >= 0; consecutive positions at least kDuplicateTolerance apart.
///
/// The waypoint headings theta_i are carried (they come with the PoseArray / Path) but the
/// controller steers on positions only, as in the paper (eq. 6-7 use (x_w, y_w)); the path
/// tangent it needs is derived from the polyline.
class Mission {
 public:
  /// Builds a mission from parallel pose and speed lists (PoseArray + Float32MultiArray).
  /// @throws std::invalid_argument if the lists are empty or of different lengths, a value is
  ///         not finite, a speed is negative, two consecutive positions coincide, or there are
  ///         more than kMaxWaypoints.
  static Mission fromPosesAndSpeeds(const std::vector<Pose2D>& poses,
                                    const std::vector<double>& speeds);

  /// Builds a mission from waypoints. @throws std::invalid_argument as fromPosesAndSpeeds.
  explicit Mission(std::vector<Waypoint> waypoints);

  std::size_t size() const { return waypoints_.size(); }
  const Waypoint& operator[](std::size_t i) const { return waypoints_[i]; }
  const std::vector<Waypoint>& waypoints() const { return waypoints_; }

  /// Length of the waypoint polyline [m].
  double length() const;

 private:
  std::vector<Waypoint> waypoints_;
};

/// Densifies a mission to spacing s (paper sec. 2.3): between W_i and W_{i+1}, with segment
/// length l_i, inserts n_i = max(ceil(l_i / s) - 1, 0) points
///   W_{i,k} = W_i + k / (n_i + 1) (W_{i+1} - W_i),  k = 1..n_i,
/// with speeds linear between v_i and v_{i+1}. Inserted points take the heading of their
/// segment, atan2(dy, dx); original waypoints keep theirs. An inserted point is never a pause:
/// on a segment between two pause waypoints (both speeds 0, where the linear rule would give 0)
/// inserted points get `between_pauses_speed`.
/// @throws std::invalid_argument if s is not finite and positive, between_pauses_speed is not
///         finite and positive, or the result would exceed kMaxWaypoints.
Mission resample(const Mission& mission, double spacing, double between_pauses_speed);

/// A pose with its planned time [s], as carried by nav_msgs/Path (/local_plan): the header
/// stamp of each PoseStamped is the time the planner expects the robot there.
struct TimedPose {
  Pose2D pose;
  double time = 0.0;
};

/// Builds a mission from a timed path, speed = ds / dt.
///
/// Waypoint i >= 1 gets the speed of the segment that ends at it, |P_i - P_{i-1}| /
/// (t_i - t_{i-1}); waypoint 0 gets the speed of the first segment. A run of consecutive
/// coincident poses (closer than kDuplicateTolerance: the plan stands still while time goes
/// on) is merged into its first pose with speed 0, i.e. a planned stop. A path of one pose, or
/// whose poses all coincide, gives one waypoint with speed 0.
/// @throws std::invalid_argument if the path is empty, a value is not finite, or the times are
///         not strictly increasing.
Mission missionFromTimedPath(const std::vector<TimedPose>& path);

}  // namespace orchard_nav::controller
