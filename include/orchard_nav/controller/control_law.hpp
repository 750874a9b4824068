// Pure geometric functions of the track controller ("Curvature-Constrained Motion Planning Method
// for Differential-Drive Mobile Robot Platforms", sec. 2.4-2.7; "the paper" below). No state, no
// clocks: each is a direct transcription of one equation so tests can hit it in isolation.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "orchard_nav/geometry/pose2d.hpp"

namespace orchard_nav::controller {

/// Euclidean distance from the robot to a point, d = sqrt((x_w - x)^2 + (y_w - y)^2) (eq. 6).
inline double distanceTo(const Pose2D& robot, double x_w, double y_w) {
  return std::hypot(x_w - robot.x, y_w - robot.y);
}

/// Heading error to a point, wrapped to (-pi, pi] (eq. 7-8):
///   theta_d = atan2(y_w - y, x_w - x),  dtheta = atan2(sin(theta_d - theta), cos(theta_d -
///   theta)).
/// Positive means the point lies to the left of the robot's forward axis.
inline double headingError(const Pose2D& robot, double x_w, double y_w) {
  const double theta_d = std::atan2(y_w - robot.y, x_w - robot.x);
  return wrapAngle(theta_d - robot.theta);
}

/// Point-to-point curvature, kappa = dtheta / max(d, eps) (eq. 9).
/// @pre eps > 0 and d >= 0.
inline double p2pCurvature(double heading_error, double distance, double eps) {
  return heading_error / std::max(distance, eps);
}

/// Saturation clip(kappa, -kappa_max, kappa_max) = min(max(kappa, -kappa_max), kappa_max)
/// (eq. 10-11). @pre kappa_max >= 0.
inline double clipCurvature(double kappa, double kappa_max) {
  return std::min(std::max(kappa, -kappa_max), kappa_max);
}

/// Pure Pursuit curvature, kappa = 2 sin(alpha) / L (eq. 15), alpha being the angle from the
/// forward axis to the lookahead point. @pre L > 0.
inline double purePursuitCurvature(double alpha, double lookahead) {
  return 2.0 * std::sin(alpha) / lookahead;
}

/// A point expressed in the robot frame (x forward, y left).
struct RobotFramePoint {
  double dx = 0.0;  ///< longitudinal offset [m]
  double dy = 0.0;  ///< lateral offset [m], positive to the left
};

/// Coordinates of the world point (x_w, y_w) in the frame of `robot`.
inline RobotFramePoint toRobotFrame(const Pose2D& robot, double x_w, double y_w) {
  const double c = std::cos(robot.theta);
  const double s = std::sin(robot.theta);
  const double ex = x_w - robot.x;
  const double ey = y_w - robot.y;
  return {c * ex + s * ey, -s * ex + c * ey};
}

/// Radius of the forward circular arc that leaves the robot tangent to its heading and passes
/// through a point at (dx, dy) in the robot frame (paper eq. 12):
///   R = (dx^2 + dy^2) / (2 |dy|).
/// Returns +infinity for a point straight ahead or behind (dy = 0).
inline double requiredTurningRadius(const RobotFramePoint& p) {
  if (p.dy == 0.0) return std::numeric_limits<double>::infinity();
  return (p.dx * p.dx + p.dy * p.dy) / (2.0 * std::abs(p.dy));
}

/// Signed curvature of that arc, regularised like eq. 9:
///   kappa_arc = 2 sin(dtheta) / max(d, eps) = 2 dy / (d max(d, eps))   (positive to the left),
/// which is 2 dy / (dx^2 + dy^2) = 1 / R for d >= eps; 0 for a point on the forward axis
/// (dy = 0). @pre eps > 0.
inline double arcCurvature(const RobotFramePoint& p, double eps) {
  if (p.dy == 0.0) return 0.0;
  const double d = std::hypot(p.dx, p.dy);
  return 2.0 * p.dy / (d * std::max(d, eps));
}

/// How far the point p lies inside the tightest forward turn towards it, the circle of radius R
/// tangent to the robot's heading on p's side (centre C = (0, sign(dy) R), sign(0) = +1):
///   m = R - |p - C|.
/// m > 0: p is inside that circle, so no forward arc with curvature <= 1 / R passes through it
/// (eq. 12 gives a radius < R), and turning at 1 / R circles C with p at distance m, forever.
/// m <= 0: the arc of radius R, or a wider one, reaches p. @pre R > 0.
inline double insideTightestTurn(const RobotFramePoint& p, double R) {
  return R - std::hypot(p.dx, p.dy - std::copysign(R, p.dy));
}

}  // namespace orchard_nav::controller
