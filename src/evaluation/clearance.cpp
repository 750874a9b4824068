#include "orchard_nav/evaluation/clearance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace orchard_nav::evaluation {

namespace {

bool finite(double v) { return std::isfinite(v); }

void requireSize(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

std::array<Point2, 4> corners(const OrientedBox& b) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const double hl = 0.5 * b.length, hw = 0.5 * b.width;
  std::array<Point2, 4> out;
  const double sx[4] = {1, -1, -1, 1};
  const double sy[4] = {1, 1, -1, -1};
  for (int i = 0; i < 4; ++i) {
    out[i] = {b.x + c * sx[i] * hl - s * sy[i] * hw, b.y + s * sx[i] * hl + c * sy[i] * hw};
  }
  return out;
}

double pointSegmentDistance(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double u =
      len2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + u * dx), p.y - (a.y + u * dy));
}

// Separating-axis test on the 4 edge normals of two rectangles: true when they overlap or touch.
bool overlap(const std::array<Point2, 4>& a, const std::array<Point2, 4>& b) {
  for (const auto* poly : {&a, &b}) {
    for (int i = 0; i < 4; ++i) {
      const Point2& p = (*poly)[i];
      const Point2& q = (*poly)[(i + 1) % 4];
      const double nx = -(q.y - p.y), ny = q.x - p.x;
      double amin = std::numeric_limits<double>::infinity(), amax = -amin;
      double bmin = amin, bmax = -amin;
      for (const auto& c : a) {
        const double d = c.x * nx + c.y * ny;
        amin = std::min(amin, d);
        amax = std::max(amax, d);
      }
      for (const auto& c : b) {
        const double d = c.x * nx + c.y * ny;
        bmin = std::min(bmin, d);
        bmax = std::max(bmax, d);
      }
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

}  // namespace

void Footprint::validate() const {
  requireSize(finite(length) && length > 0.0, "Footprint.length: expected > 0 m");
  requireSize(finite(width) && width > 0.0, "Footprint.width: expected > 0 m");
  requireSize(finite(forward_offset), "Footprint.forward_offset: expected a finite value");
}

OrientedBox Footprint::at(const Pose2D& pose) const {
  return {pose.x + forward_offset * std::cos(pose.theta),
          pose.y + forward_offset * std::sin(pose.theta), pose.theta, length, width};
}

void Obstacles::validate() const {
  auto check_circle = [](const Circle& c, const std::string& name) {
    requireSize(finite(c.x) && finite(c.y) && finite(c.radius) && c.radius >= 0.0,
                name + ": expected a finite centre and radius >= 0");
  };
  for (std::size_t i = 0; i < circles.size(); ++i)
    check_circle(circles[i], "circle " + std::to_string(i));
  for (std::size_t i = 0; i < trunks.size(); ++i)
    check_circle(trunks[i], "trunk " + std::to_string(i));
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const auto& b = boxes[i];
    requireSize(finite(b.x) && finite(b.y) && finite(b.yaw) && finite(b.length) &&
                    finite(b.width) && b.length >= 0.0 && b.width >= 0.0,
                "box " + std::to_string(i) + ": expected finite values and sizes >= 0");
  }
}

double distance(const OrientedBox& box, const Circle& circle) {
  // Circle centre in the box frame, clamped onto the rectangle: the nearest point.
  const double c = std::cos(box.yaw), s = std::sin(box.yaw);
  const double dx = circle.x - box.x, dy = circle.y - box.y;
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
  const double ex = std::max(std::abs(lx) - 0.5 * box.length, 0.0);
  const double ey = std::max(std::abs(ly) - 0.5 * box.width, 0.0);
  return std::max(std::hypot(ex, ey) - circle.radius, 0.0);
}

double distance(const OrientedBox& a, const OrientedBox& b) {
  const auto ca = corners(a), cb = corners(b);
  if (overlap(ca, cb)) return 0.0;
  // Disjoint convex polygons: the distance is attained between a vertex of one and an edge
  // of the other.
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      d = std::min(d, pointSegmentDistance(ca[i], cb[j], cb[(j + 1) % 4]));
      d = std::min(d, pointSegmentDistance(cb[i], ca[j], ca[(j + 1) % 4]));
    }
  }
  return d;
}

ClearanceResult minimumClearance(const Trajectory& trajectory, const Footprint& footprint,
                                 const Obstacles& obstacles) {
  footprint.validate();
  obstacles.validate();
  validateTrajectory(trajectory, "minimumClearance", 1);
  ClearanceResult r;
  r.min_clearance = std::numeric_limits<double>::infinity();
  r.time = trajectory.front().t;
  for (const auto& s : trajectory) {
    const OrientedBox fp = footprint.at({s.x, s.y, s.theta});
    auto consider = [&](double d, const char* kind, std::size_t i) {
      if (d < r.min_clearance) {
        r.min_clearance = d;
        r.time = s.t;
        r.nearest = std::string(kind) + " " + std::to_string(i);
      }
    };
    for (std::size_t i = 0; i < obstacles.circles.size(); ++i) {
      consider(distance(fp, obstacles.circles[i]), "circle", i);
    }
    for (std::size_t i = 0; i < obstacles.boxes.size(); ++i) {
      consider(distance(fp, obstacles.boxes[i]), "box", i);
    }
    for (std::size_t i = 0; i < obstacles.trunks.size(); ++i) {
      consider(distance(fp, obstacles.trunks[i]), "trunk", i);
    }
  }
  r.collision = r.min_clearance <= 0.0;
  return r;
}

}  // namespace orchard_nav::evaluation
