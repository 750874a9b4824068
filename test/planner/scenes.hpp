// Orchard scenes for the planner tests and benchmark: a straight task path along y = 0 down a
// row whose tree lines stand at y = +-2.25 m (row spacing 4.5 m, plant spacing 1.5 m, as in the
// Smooth-Planner field trials), trunks sampled as vertical cylinders of points.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "orchard_nav/planner/planning_types.hpp"

namespace orchard_nav::planner::scenes {

constexpr double kRowHalfWidth = 2.25;    ///< tree lines at y = +-2.25 m
constexpr double kPlantSpacing = 1.5;     ///< [m]
constexpr double kTrunkRadius = 0.10;     ///< [m]
constexpr double kObstacleRadius = 0.25;  ///< the obstacle on the path [m]

/// Points on a vertical cylinder of radius r at (cx, cy): `ring` points per ring, rings at
/// z = 0.2, 0.4, ..., 1.0 m.
inline void appendCylinder(std::vector<Eigen::Vector3f>& cloud, double cx, double cy, double r,
                           int ring = 16) {
  for (int h = 1; h <= 5; ++h) {
    for (int k = 0; k < ring; ++k) {
      const double a = 2.0 * M_PI * k / ring;
      cloud.emplace_back(static_cast<float>(cx + r * std::cos(a)),
                         static_cast<float>(cy + r * std::sin(a)), static_cast<float>(0.2 * h));
    }
  }
}

/// Both tree lines from x_min to x_max.
inline void appendTreeRows(std::vector<Eigen::Vector3f>& cloud, double x_min, double x_max,
                           int ring = 16) {
  for (double x = x_min; x <= x_max + 1e-9; x += kPlantSpacing) {
    appendCylinder(cloud, x, kRowHalfWidth, kTrunkRadius, ring);
    appendCylinder(cloud, x, -kRowHalfWidth, kTrunkRadius, ring);
  }
}

/// A wall of points across the whole row at x (spacing 0.05 m, z = 0.5 m).
inline void appendWall(std::vector<Eigen::Vector3f>& cloud, double x) {
  for (double y = -kRowHalfWidth; y <= kRowHalfWidth + 1e-9; y += 0.05) {
    cloud.emplace_back(static_cast<float>(x), static_cast<float>(y), 0.5f);
  }
}

/// Straight task path along y = 0 from x0 to x1, a point every `spacing` metres.
inline std::vector<Eigen::Vector2d> straightPath(double x0, double x1, double spacing = 0.5) {
  std::vector<Eigen::Vector2d> path;
  const int n = static_cast<int>(std::round((x1 - x0) / spacing));
  for (int k = 0; k <= n; ++k) path.emplace_back(x0 + (x1 - x0) * k / n, 0.0);
  return path;
}

struct Scene {
  std::vector<Eigen::Vector2d> path;
  std::vector<Eigen::Vector3f> cloud;
  Eigen::Vector2d obstacle_centre = Eigen::Vector2d::Constant(NAN);
};

/// Open row: trees only, path from x = 0 to 40 m.
inline Scene openRow(int ring = 16) {
  Scene s;
  s.path = straightPath(0.0, 40.0);
  appendTreeRows(s.cloud, -3.0, 43.0, ring);
  return s;
}

/// The paper's avoidance scene: the open row plus one round obstacle on the path at x.
inline Scene rowWithObstacle(double obstacle_x = 6.0, int ring = 16) {
  Scene s = openRow(ring);
  s.obstacle_centre = Eigen::Vector2d(obstacle_x, 0.0);
  appendCylinder(s.cloud, obstacle_x, 0.0, kObstacleRadius, 2 * ring);
  return s;
}

/// Points on the outline of an axis-aligned box footprint centred at (cx, cy), `length` along x
/// and `width` along y, every 0.05 m, at z = 0.2, 0.4, ..., 1.0 m (what a LiDAR or the scenario
/// runner's oracle cloud gives for a bin on the path).
inline void appendBox(std::vector<Eigen::Vector3f>& cloud, double cx, double cy, double length,
                      double width) {
  const double step = 0.05;
  auto add = [&](double x, double y) {
    for (int h = 1; h <= 5; ++h)
      cloud.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(0.2 * h));
  };
  const int nx = static_cast<int>(std::round(length / step));
  const int ny = static_cast<int>(std::round(width / step));
  for (int k = 0; k <= nx; ++k) {
    add(cx - 0.5 * length + length * k / nx, cy - 0.5 * width);
    add(cx - 0.5 * length + length * k / nx, cy + 0.5 * width);
  }
  for (int k = 1; k < ny; ++k) {
    add(cx - 0.5 * length, cy - 0.5 * width + width * k / ny);
    add(cx + 0.5 * length, cy - 0.5 * width + width * k / ny);
  }
}

/// The closed-loop scenario's scene (params/scenarios/ci_smoke.yaml): a 0.6 m deep, 1.0 m wide
/// box on the path at x = box_x, with a trunk of each tree line level with it (trees every
/// 1.5 m from box_x - 9 m). The gap between the box side (|y| = 0.5) and the trunk surface
/// (|y| = 2.25 - 0.10) is 1.65 m, so a robot centre can keep at most 0.825 m from both: only
/// 0.10 m more than d_safe = 0.725 m on each side - the tightest place of the manoeuvre.
inline Scene rowWithBox(double box_x = 5.0) {
  Scene s;
  s.path = straightPath(0.0, 20.0);
  appendTreeRows(s.cloud, box_x - 9.0, 23.0);
  s.obstacle_centre = Eigen::Vector2d(box_x, 0.0);
  appendBox(s.cloud, box_x, 0.0, 0.6, 1.0);
  return s;
}

/// A row blocked wall to wall at x.
inline Scene blockedRow(double wall_x = 5.0) {
  Scene s = openRow();
  appendWall(s.cloud, wall_x);
  return s;
}

/// Request for a robot at (x, y, theta) moving at `speed`, at `time`.
inline PlanningRequest makeRequest(const Scene& scene, double x, double y, double theta,
                                   double speed, double time) {
  PlanningRequest r;
  r.pose = {x, y, theta};
  r.speed = speed;
  r.time = time;
  r.path = scene.path;
  r.obstacle_points = scene.cloud;
  return r;
}

}  // namespace orchard_nav::planner::scenes
