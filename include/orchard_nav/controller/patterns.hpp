// Waypoint patterns of the evaluation (sec. 3, Table 2) of "Curvature-Constrained Motion Planning
// Method for Differential-Drive Mobile Robot Platforms" ("the paper"): straight, curved and
// zig-zag, each sampled at a waypoint spacing (sparse 2.0 m, medium 1.0 m, dense 0.5 m). The paper
// names the patterns but gives no dimensions; the defaults below are this project's choice, sized
// for a 4.5 m orchard row and documented so the scenario runner and the tests agree.
// Every pattern starts at the origin heading +x; all waypoints carry the same speed.
#pragma once

#include <cstddef>
#include <string>

#include "orchard_nav/controller/mission.hpp"

namespace orchard_nav::controller {

/// The three evaluation patterns.
enum class Pattern { kStraight, kCurved, kZigZag };

/// "straight", "curved", "zigzag".
std::string toString(Pattern pattern);

/// Parses a pattern name. @throws std::invalid_argument for any other spelling.
Pattern patternFromString(const std::string& name);

/// Dimensions of the patterns [m, rad]; the defaults are divisible by 0.5, 1.0 and 2.0 m.
struct PatternGeometry {
  double straight_length = 10.0;   ///< straight: length along +x
  double curve_radius = 8.0;       ///< curved: radius of the left-turning arc
  double curve_length = 10.0;      ///< curved: arc length (10 m / 8 m = 1.25 rad of turn)
  double zigzag_leg_length = 4.0;  ///< zig-zag: length of each leg
  double zigzag_leg_angle = 0.7853981633974483;  ///< zig-zag: |leg heading|, pi/4 (90 deg turns)
  std::size_t zigzag_legs = 3;  ///< zig-zag: number of legs, headings +a, -a, +a, ...
};

/// Straight line from (0, 0) to (length, 0); headings 0.
/// Each pattern places waypoints at equal arc-length intervals of at most `spacing` along its
/// curve (exactly `spacing` when it divides the length), ends included; headings are the curve
/// tangent (zig-zag corners: the bisector of the two legs).
/// @throws std::invalid_argument for a non-positive or non-finite dimension, spacing or speed.
Mission straightPattern(double length, double spacing, double speed);

/// Left arc of `radius` from (0, 0) heading +x, of arc length `length`; curvature 1 / radius.
Mission curvedPattern(double radius, double length, double spacing, double speed);

/// Zig-zag polyline of `legs` legs of `leg_length`, leg k heading (-1)^k leg_angle.
/// Waypoints are sampled on each leg separately so every corner is a waypoint.
/// @pre 0 < leg_angle < pi/2, legs >= 1.
Mission zigzagPattern(double leg_length, double leg_angle, std::size_t legs, double spacing,
                      double speed);

/// The named pattern with `geometry`, at `spacing` and `speed`.
Mission makePattern(Pattern pattern, double spacing, double speed,
                    const PatternGeometry& geometry = PatternGeometry{});

}  // namespace orchard_nav::controller
