// Waypoints for the point-to-point laws from a dense planned trajectory (/local_plan, 0.1 m
// between poses): the controller paper's resampling rule applied to the plan's arc length.
//
// Aimed at the next pose of a 0.1 m dense plan, the P2P law sees d < eps and a heading error
// that is mostly tracking noise; at the paper's waypoint spacing s (0.5-2 m in its Table 2) the
// law works as the paper drives it.
#pragma once

#include <optional>

#include "orchard_nav/controller/mission.hpp"
#include "orchard_nav/controller/route.hpp"

namespace orchard_nav::controller {

/// Thins a dense mission to waypoints `spacing` apart along its arc length.
///
/// The stops (the first and the last waypoint and every zero-speed waypoint) are kept, and so is
/// `keep` (the waypoint the controller is driving to, so that the waypoints of consecutive plans
/// coincide and the robot closes in on one instead of chasing a point that stays `spacing` ahead)
/// when its projection on the dense polyline lies within `keep_tolerance` of it and strictly
/// inside. Each stretch of arc length l between two consecutive kept points gets
/// n = max(ceil(l / s) - 1, 0) interior waypoints (the paper's resampling rule, sec. 2.3, applied
/// to l), at equal arc-length steps l / (n + 1) <= s along the dense polyline; position and speed
/// are interpolated on the dense segment there, the heading is that segment's direction.
/// @pre spacing finite and > 0.
/// @throws std::invalid_argument for a spacing that is not finite and positive.
Mission waypointsAlongArcLength(const Mission& dense, double spacing,
                                const std::optional<Vec2>& keep = std::nullopt,
                                double keep_tolerance = 0.0);

}  // namespace orchard_nav::controller
