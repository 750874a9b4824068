// Planar poses and angles shared by every core library (REP 103: SI units, x forward,
// angles in radians, counter-clockwise positive).
#pragma once

#include <cmath>

namespace orchard_nav {

/// A pose in the plane: position (x, y) in metres and heading theta in radians.
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

/// Wraps an angle to (-pi, pi] via atan2(sin a, cos a), the form "Curvature-Constrained Motion
/// Planning Method for Differential-Drive Mobile Robot Platforms" uses.
inline double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

/// Yaw of a unit quaternion (x, y, z, w), rotation about +z.
inline double yawFromQuaternion(double qx, double qy, double qz, double qw) {
  return std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
}

/// Whether every coordinate of the pose is finite.
inline bool isFinite(const Pose2D& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

}  // namespace orchard_nav
