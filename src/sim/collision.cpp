#include "orchard_nav/sim/collision.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace orchard_nav::sim {
namespace {

// Point q in the rectangle frame.
Eigen::Vector2d toLocal(const OrientedRectangle& r, const Eigen::Vector2d& p) {
  const double c = std::cos(r.yaw);
  const double s = std::sin(r.yaw);
  const Eigen::Vector2d d = p - r.center;
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

double signedDistanceToPoint(const OrientedRectangle& r, const Eigen::Vector2d& p) {
  const Eigen::Vector2d q = toLocal(r, p);
  const double ex = std::abs(q.x()) - r.half_length;
  const double ey = std::abs(q.y()) - r.half_width;
  if (ex <= 0.0 && ey <= 0.0) {
    return std::max(ex, ey);
  }
  return std::hypot(std::max(ex, 0.0), std::max(ey, 0.0));
}

std::array<Eigen::Vector2d, 4> corners(const OrientedRectangle& r) {
  const Eigen::Vector2d u(std::cos(r.yaw), std::sin(r.yaw));
  const Eigen::Vector2d v(-u.y(), u.x());
  const Eigen::Vector2d a = r.half_length * u;
  const Eigen::Vector2d b = r.half_width * v;
  return {r.center + a + b, r.center - a + b, r.center - a - b, r.center + a - b};
}

OrientedRectangle rectangleOf(const OrientedBox& box) {
  return {Eigen::Vector2d(box.cx, box.cy), box.yaw, box.half_length, box.half_width};
}

Circle circleOf(const VerticalCylinder& c) { return {Eigen::Vector2d(c.cx, c.cy), c.radius}; }

// Calls f(ObjectRef, signed distance) for every solid object of the world.
template <class F>
void forEachSolid(const World& world, const OrientedRectangle& footprint, F&& f) {
  for (std::size_t i = 0; i < world.trees().size(); ++i) {
    f(ObjectRef{ObjectKind::kTrunk, i},
      signedDistance(footprint, circleOf(world.trees()[i].trunk)));
  }
  for (std::size_t i = 0; i < world.boxes().size(); ++i) {
    f(ObjectRef{ObjectKind::kBox, i},
      signedDistance(footprint, rectangleOf(world.boxes()[i].shape)));
  }
  for (std::size_t i = 0; i < world.cylinders().size(); ++i) {
    f(ObjectRef{ObjectKind::kCylinder, i},
      signedDistance(footprint, circleOf(world.cylinders()[i].shape)));
  }
}

}  // namespace

OrientedRectangle footprintAt(const Pose2D& pose, const TrackedVehicleParameters& vehicle) {
  const Eigen::Vector2d heading(std::cos(pose.theta), std::sin(pose.theta));
  return {Eigen::Vector2d(pose.x, pose.y) + vehicle.footprint_offset_x * heading, pose.theta,
          0.5 * vehicle.length, 0.5 * vehicle.width};
}

double signedDistance(const OrientedRectangle& rectangle, const Circle& circle) {
  return signedDistanceToPoint(rectangle, circle.center) - circle.radius;
}

double signedDistance(const OrientedRectangle& a, const OrientedRectangle& b) {
  const std::array<Eigen::Vector2d, 4> ca = corners(a);
  const std::array<Eigen::Vector2d, 4> cb = corners(b);
  const std::array<Eigen::Vector2d, 4> axes = {Eigen::Vector2d(std::cos(a.yaw), std::sin(a.yaw)),
                                               Eigen::Vector2d(-std::sin(a.yaw), std::cos(a.yaw)),
                                               Eigen::Vector2d(std::cos(b.yaw), std::sin(b.yaw)),
                                               Eigen::Vector2d(-std::sin(b.yaw), std::cos(b.yaw))};
  double min_overlap = std::numeric_limits<double>::infinity();
  bool separated = false;
  for (const Eigen::Vector2d& axis : axes) {
    double a_lo = std::numeric_limits<double>::infinity();
    double a_hi = -a_lo;
    double b_lo = a_lo;
    double b_hi = -a_lo;
    for (int k = 0; k < 4; ++k) {
      const double pa = ca[k].dot(axis);
      const double pb = cb[k].dot(axis);
      a_lo = std::min(a_lo, pa);
      a_hi = std::max(a_hi, pa);
      b_lo = std::min(b_lo, pb);
      b_hi = std::max(b_hi, pb);
    }
    const double overlap = std::min(a_hi - b_lo, b_hi - a_lo);
    if (overlap < 0.0) {
      separated = true;
      break;
    }
    min_overlap = std::min(min_overlap, overlap);
  }
  if (!separated) {
    return -min_overlap;
  }
  double d = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    d = std::min(d, signedDistanceToPoint(b, ca[k]));
    d = std::min(d, signedDistanceToPoint(a, cb[k]));
  }
  return d;
}

CollisionReport checkCollision(const World& world, const OrientedRectangle& footprint) {
  CollisionReport report;
  forEachSolid(world, footprint, [&](const ObjectRef& ref, double distance) {
    if (distance <= 0.0) {
      report.objects.push_back(ref);
    }
  });
  report.colliding = !report.objects.empty();
  return report;
}

Clearance minimumClearance(const World& world, const OrientedRectangle& footprint) {
  Clearance clearance;
  forEachSolid(world, footprint, [&](const ObjectRef& ref, double distance) {
    if (distance < clearance.distance) {
      clearance.distance = distance;
      clearance.nearest = ref;
    }
  });
  return clearance;
}

}  // namespace orchard_nav::sim
