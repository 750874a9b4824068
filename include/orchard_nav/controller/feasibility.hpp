// Feasibility check run when a mission arrives: waypoints the robot cannot reach by a forward
// arc within its turning limit are listed up front instead of being discovered by driving into
// them ("Curvature-Constrained Motion Planning Method for Differential-Drive Mobile Robot
// Platforms", sec. 3, "Limitations": "behind the vehicle, or require curvature exceeding the
// minimum turning radius").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "orchard_nav/controller/mission.hpp"
#include "orchard_nav/geometry/pose2d.hpp"

namespace orchard_nav::controller {

/// Why a waypoint is listed.
enum class FeasibilityReason {
  /// The waypoint lies behind the approach pose (dx < 0): reaching it needs a turn of more than
  /// 90 degrees, i.e. a loop, since the controller never turns in place.
  kBehind,
  /// The forward arc through the waypoint, R = (dx^2 + dy^2) / (2 |dy|), is tighter than R_min.
  kTurnTooTight,
  /// The waypoint speed exceeds Parameters::max_speed; it will be commanded at max_speed.
  kSpeedAboveLimit,
};

/// Lower-case name of a reason ("behind", "turn_too_tight", "speed_above_limit").
std::string toString(FeasibilityReason reason);

/// One listed waypoint.
struct FeasibilityIssue {
  std::size_t index = 0;  ///< waypoint index in the mission as driven (after resampling)
  FeasibilityReason reason = FeasibilityReason::kBehind;
  double dx = 0.0;               ///< longitudinal offset in the approach frame [m]
  double dy = 0.0;               ///< lateral offset in the approach frame [m]
  double required_radius = 0.0;  ///< R of the forward arc [m] (+inf if straight ahead/behind)
  std::string message;           ///< one human-readable line
};

/// Result of checkFeasibility(); empty issues means every waypoint is reachable by forward arcs.
struct FeasibilityReport {
  std::vector<FeasibilityIssue> issues;
  bool feasible() const { return issues.empty(); }
};

/// Checks waypoints first_index..N-1 of `mission`.
///
/// The approach pose of the first checked waypoint is `robot`; the approach pose of waypoint i
/// after it is W_{i-1} with the heading the robot has on arrival there, approximated by the
/// direction of the segment into W_{i-1} (from the robot for the first one). Each waypoint is
/// expressed in its approach frame as (dx, dy); it is listed as kBehind when dx < 0 and as
/// kTurnTooTight when R = (dx^2 + dy^2) / (2 |dy|) < min_turning_radius (both can apply). A first
/// waypoint already within reach_radius of the robot is skipped (it counts as reached).
/// @pre min_turning_radius > 0, reach_radius > 0, max_speed > 0, robot finite.
/// @throws std::invalid_argument if a precondition does not hold.
FeasibilityReport checkFeasibility(const Mission& mission, std::size_t first_index,
                                   const Pose2D& robot, double min_turning_radius,
                                   double reach_radius, double max_speed);

}  // namespace orchard_nav::controller
