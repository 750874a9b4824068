#include "orchard_nav/sim/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace orchard_nav::sim {
namespace {

// Directions closer than this to a plane's orientation are treated as parallel to it.
constexpr double kParallelEpsilon = 1e-12;

// Roots of a·t² + b·t + c = 0 in ascending order (a > 0); false when there is no real root.
// Uses the cancellation-free form q = −(b + sign(b)·√disc)/2, t = q/a, c/q.
bool solveQuadratic(double a, double b, double c, double* t0, double* t1) {
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) {
    return false;
  }
  const double sq = std::sqrt(disc);
  const double q = -0.5 * (b + std::copysign(sq, b));
  if (q == 0.0) {
    *t0 = *t1 = 0.0;
    return true;
  }
  *t0 = q / a;
  *t1 = c / q;
  if (*t0 > *t1) {
    std::swap(*t0, *t1);
  }
  return true;
}

}  // namespace

std::optional<SurfaceHit> intersect(const Ray& ray, const VerticalCylinder& cyl, double t_min,
                                    double t_max) {
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& d = ray.direction;
  std::optional<SurfaceHit> best;
  const double ox = o.x() - cyl.cx;
  const double oy = o.y() - cyl.cy;
  const double r2 = cyl.radius * cyl.radius;

  // Side: (ox + t·dx)² + (oy + t·dy)² = r².
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > kParallelEpsilon) {
    const double b = 2.0 * (ox * d.x() + oy * d.y());
    const double c = ox * ox + oy * oy - r2;
    double t0 = 0.0;
    double t1 = 0.0;
    if (solveQuadratic(a, b, c, &t0, &t1)) {
      for (const double t : {t0, t1}) {
        if (t <= t_min || t >= t_max) {
          continue;
        }
        const double z = o.z() + t * d.z();
        if (z < cyl.z_min || z > cyl.z_max) {
          continue;
        }
        const Eigen::Vector3d n((ox + t * d.x()) / cyl.radius, (oy + t * d.y()) / cyl.radius, 0.0);
        best = SurfaceHit{t, n};
        t_max = t;
        break;
      }
    }
  }
  // Caps: z(t) = z_cap inside the disc.
  if (std::abs(d.z()) > kParallelEpsilon) {
    for (const double z_cap : {cyl.z_min, cyl.z_max}) {
      const double t = (z_cap - o.z()) / d.z();
      if (t <= t_min || t >= t_max) {
        continue;
      }
      const double px = ox + t * d.x();
      const double py = oy + t * d.y();
      if (px * px + py * py > r2) {
        continue;
      }
      const double nz = (z_cap == cyl.z_max) ? 1.0 : -1.0;
      best = SurfaceHit{t, Eigen::Vector3d(0.0, 0.0, nz)};
      t_max = t;
    }
  }
  return best;
}

std::optional<SurfaceHit> intersect(const Ray& ray, const OrientedBox& box, double t_min,
                                    double t_max) {
  // Ray in the box frame: rotate by −yaw about the box centre.
  const double c = std::cos(box.yaw);
  const double s = std::sin(box.yaw);
  const double dx = ray.origin.x() - box.cx;
  const double dy = ray.origin.y() - box.cy;
  const double o[3] = {c * dx + s * dy, -s * dx + c * dy,
                       ray.origin.z() - 0.5 * (box.z_min + box.z_max)};
  const double d[3] = {c * ray.direction.x() + s * ray.direction.y(),
                       -s * ray.direction.x() + c * ray.direction.y(), ray.direction.z()};
  const double h[3] = {box.half_length, box.half_width, 0.5 * (box.z_max - box.z_min)};

  double t_enter = -std::numeric_limits<double>::infinity();
  double t_exit = std::numeric_limits<double>::infinity();
  int enter_axis = -1;
  double enter_sign = 0.0;
  int exit_axis = -1;
  double exit_sign = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < kParallelEpsilon) {
      if (o[i] < -h[i] || o[i] > h[i]) {
        return std::nullopt;
      }
      continue;
    }
    double t_near = (-h[i] - o[i]) / d[i];
    double t_far = (h[i] - o[i]) / d[i];
    // The plane crossed first is the one facing the ray: −h for d > 0, +h for d < 0.
    double near_sign = -1.0;
    if (t_near > t_far) {
      std::swap(t_near, t_far);
      near_sign = 1.0;
    }
    if (t_near > t_enter) {
      t_enter = t_near;
      enter_axis = i;
      enter_sign = near_sign;
    }
    if (t_far < t_exit) {
      t_exit = t_far;
      exit_axis = i;
      exit_sign = -near_sign;
    }
  }
  if (t_enter > t_exit) {
    return std::nullopt;
  }
  double t = 0.0;
  int axis = -1;
  double sign = 0.0;
  if (t_enter > t_min && t_enter < t_max) {
    t = t_enter;
    axis = enter_axis;
    sign = enter_sign;
  } else if (t_enter <= t_min && t_exit > t_min && t_exit < t_max) {
    t = t_exit;
    axis = exit_axis;
    sign = exit_sign;
  } else {
    return std::nullopt;
  }
  // Normal back to the world frame (rotate by +yaw).
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  if (axis == 0) {
    n = Eigen::Vector3d(c * sign, s * sign, 0.0);
  } else if (axis == 1) {
    n = Eigen::Vector3d(-s * sign, c * sign, 0.0);
  } else {
    n = Eigen::Vector3d(0.0, 0.0, sign);
  }
  return SurfaceHit{t, n};
}

std::optional<SurfaceHit> intersect(const Ray& ray, const Ellipsoid& e, double t_min,
                                    double t_max) {
  const Eigen::Vector3d o = (ray.origin - e.center).cwiseQuotient(e.radii);
  const Eigen::Vector3d d = ray.direction.cwiseQuotient(e.radii);
  double t0 = 0.0;
  double t1 = 0.0;
  if (!solveQuadratic(d.squaredNorm(), 2.0 * o.dot(d), o.squaredNorm() - 1.0, &t0, &t1)) {
    return std::nullopt;
  }
  for (const double t : {t0, t1}) {
    if (t > t_min && t < t_max) {
      const Eigen::Vector3d p = ray.origin + t * ray.direction - e.center;
      const Eigen::Vector3d grad = p.cwiseQuotient(e.radii.cwiseProduct(e.radii));
      return SurfaceHit{t, grad.normalized()};
    }
  }
  return std::nullopt;
}

AxisAlignedBounds boundsOf(const VerticalCylinder& c) {
  return {c.cx - c.radius, c.cy - c.radius, c.cx + c.radius, c.cy + c.radius, c.z_min, c.z_max};
}

AxisAlignedBounds boundsOf(const OrientedBox& b) {
  // Half extents of the rotated rectangle's bounding box.
  const double ac = std::abs(std::cos(b.yaw));
  const double as = std::abs(std::sin(b.yaw));
  const double ex = ac * b.half_length + as * b.half_width;
  const double ey = as * b.half_length + ac * b.half_width;
  return {b.cx - ex, b.cy - ey, b.cx + ex, b.cy + ey, b.z_min, b.z_max};
}

AxisAlignedBounds boundsOf(const Ellipsoid& e) {
  return {e.center.x() - e.radii.x(), e.center.y() - e.radii.y(), e.center.x() + e.radii.x(),
          e.center.y() + e.radii.y(), e.center.z() - e.radii.z(), e.center.z() + e.radii.z()};
}

}  // namespace orchard_nav::sim
