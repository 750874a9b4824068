// Obstacles, the robot footprint, and the clearance between them.
#pragma once

#include <string>
#include <vector>

#include "orchard_nav/evaluation/trajectory.hpp"
#include "orchard_nav/geometry/pose2d.hpp"

namespace orchard_nav::evaluation {

/// A disc: centre (x, y) [m], radius [m] >= 0 (an obstacle, or a tree trunk).
struct Circle {
  double x = 0.0;
  double y = 0.0;
  double radius = 0.0;
};

/// An oriented rectangle: centre (x, y) [m], yaw [rad], full extents length (along yaw) and
/// width [m], both >= 0.
struct OrientedBox {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  double length = 0.0;
  double width = 0.0;
};

/// The robot's bounding box, L × W, as "Smooth-Planner: a robust gradient-based local trajectory
/// planning method for non-holonomic orchard robots" abstracts the tracked robot.
struct Footprint {
  /// Length along the robot's x axis [m], > 0.
  double length = 1.0;
  /// Width along the robot's y axis [m], > 0.
  double width = 0.7;
  /// Position of the rectangle's centre ahead of base_link along x [m] (0: centred).
  double forward_offset = 0.0;

  /// @throws std::invalid_argument naming the field when length or width is not > 0 or a
  /// value is not finite.
  void validate() const;
  /// The rectangle occupied at `pose` (base_link pose in odom).
  OrientedBox at(const Pose2D& pose) const;
};

/// What the robot must keep clear of: obstacles placed in the row and the trunks of the trees.
struct Obstacles {
  std::vector<Circle> circles;
  std::vector<OrientedBox> boxes;
  std::vector<Circle> trunks;

  bool empty() const { return circles.empty() && boxes.empty() && trunks.empty(); }
  /// @throws std::invalid_argument naming the element when a size is negative or not finite.
  void validate() const;
};

/// Euclidean distance [m] between the closed sets; 0 when they touch or overlap.
double distance(const OrientedBox& box, const Circle& circle);
double distance(const OrientedBox& a, const OrientedBox& b);

/// The smallest footprint-to-obstacle distance along a trajectory.
struct ClearanceResult {
  /// min over samples k and obstacles j of distance(footprint.at(pose_k), obstacle_j) [m];
  /// +infinity when there are no obstacles.
  double min_clearance = 0.0;
  /// Time [s] of the sample where the minimum occurs (first one on ties).
  double time = 0.0;
  /// Which obstacle: "circle 0", "box 2", "trunk 14"; empty when there are none.
  std::string nearest;
  /// Whether some sample's footprint touches or overlaps an obstacle (min_clearance == 0).
  bool collision = false;
};

/// Footprint clearance at every sample (only at the samples: a fast robot sampled sparsely
/// can pass through a thin obstacle between two samples - evaluate at the full rate).
ClearanceResult minimumClearance(const Trajectory& trajectory, const Footprint& footprint,
                                 const Obstacles& obstacles);

}  // namespace orchard_nav::evaluation
