// Footprint collision and clearance against the world's solid objects, in the plane.
//
// The vehicle is the oriented rectangle L × W at its true pose. Obstacles are trunks and
// cylinder obstacles (circles of their radius) and box obstacles (oriented rectangles).
// Canopies are left out on purpose: they hang above the vehicle and are soft, and Smooth-Planner
// measures safety to the row boundary separately. Distances are signed: positive is the gap
// between the shapes, negative the depth of penetration (the shortest translation separating
// them); contact (distance ≤ 0) is a collision.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "orchard_nav/geometry/pose2d.hpp"
#include "orchard_nav/sim/tracked_vehicle.hpp"
#include "orchard_nav/sim/world.hpp"

namespace orchard_nav::sim {

struct Circle {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< [m]
  double radius = 0.0;                               ///< [m], ≥ 0
};

struct OrientedRectangle {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< [m]
  double yaw = 0.0;                                  ///< [rad]
  double half_length = 0.0;                          ///< along its x [m], ≥ 0
  double half_width = 0.0;                           ///< along its y [m], ≥ 0
};

/// The footprint at a base_link pose: centre = pose + footprint_offset_x along the heading.
OrientedRectangle footprintAt(const Pose2D& pose, const TrackedVehicleParameters& vehicle);

/// Signed distance from a rectangle to a circle: sd_R(c) − r, where sd_R(c) is
/// ‖(max(|q_x|−a, 0), max(|q_y|−b, 0))‖ outside and max(|q_x|−a, |q_y|−b) inside, q being c in
/// the rectangle frame and (a, b) its half extents.
double signedDistance(const OrientedRectangle& rectangle, const Circle& circle);

/// Signed distance between two rectangles. Separated (some axis of either rectangle
/// separates their projections): the smallest corner-to-other-rectangle distance (for convex
/// polygons the closest pair is a vertex and an edge). Overlapping: minus the smallest
/// projection overlap over the four edge normals (separating axis theorem).
double signedDistance(const OrientedRectangle& a, const OrientedRectangle& b);

/// Objects the footprint touches or overlaps (signed distance ≤ 0), in world order.
struct CollisionReport {
  bool colliding = false;
  std::vector<ObjectRef> objects;
};

CollisionReport checkCollision(const World& world, const OrientedRectangle& footprint);

/// Smallest signed distance from the footprint to any trunk, box or cylinder, and which one;
/// distance = +∞ and nearest.kind = kNone in a world without such objects.
struct Clearance {
  double distance = std::numeric_limits<double>::infinity();  ///< [m]
  ObjectRef nearest;
};

Clearance minimumClearance(const World& world, const OrientedRectangle& footprint);

}  // namespace orchard_nav::sim
