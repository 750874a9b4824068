#include "orchard_nav/runner/scene.hpp"

#include <cmath>

namespace orchard_nav::runner {
namespace {

void ring(std::vector<CloudPoint>& out, const sim::VerticalCylinder& c, double step) {
  const int n = std::max(6, static_cast<int>(std::ceil(2 * M_PI * c.radius / step)));
  for (double dz : {0.3, 0.6}) {
    if (c.z_min + dz > c.z_max) continue;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      out.push_back({static_cast<float>(c.cx + c.radius * std::cos(a)),
                     static_cast<float>(c.cy + c.radius * std::sin(a)),
                     static_cast<float>(c.z_min + dz)});
    }
  }
}

void outline(std::vector<CloudPoint>& out, const sim::OrientedBox& b, double step) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const double corners[4][2] = {{b.half_length, b.half_width},
                                {-b.half_length, b.half_width},
                                {-b.half_length, -b.half_width},
                                {b.half_length, -b.half_width}};
  for (double dz : {0.3, 0.6}) {
    const double z = std::min(b.z_min + dz, b.z_max);
    for (int e = 0; e < 4; ++e) {
      const double* p = corners[e];
      const double* q = corners[(e + 1) % 4];
      const double len = std::hypot(q[0] - p[0], q[1] - p[1]);
      const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
      for (int i = 0; i < n; ++i) {
        const double u = static_cast<double>(i) / n;
        const double lx = p[0] + u * (q[0] - p[0]), ly = p[1] + u * (q[1] - p[1]);
        out.push_back({static_cast<float>(b.cx + c * lx - s * ly),
                       static_cast<float>(b.cy + s * lx + c * ly), static_cast<float>(z)});
      }
    }
  }
}

}  // namespace

evaluation::Obstacles obstaclesOf(const sim::World& world) {
  evaluation::Obstacles obstacles;
  for (const auto& tree : world.trees()) {
    obstacles.trunks.push_back({tree.trunk.cx, tree.trunk.cy, tree.trunk.radius});
  }
  for (const auto& box : world.boxes()) {
    obstacles.boxes.push_back({box.shape.cx, box.shape.cy, box.shape.yaw, 2 * box.shape.half_length,
                               2 * box.shape.half_width});
  }
  for (const auto& cylinder : world.cylinders()) {
    obstacles.circles.push_back({cylinder.shape.cx, cylinder.shape.cy, cylinder.shape.radius});
  }
  return obstacles;
}

std::vector<CloudPoint> oracleCloud(const sim::World& world, double step) {
  std::vector<CloudPoint> points;
  for (const auto& tree : world.trees()) ring(points, tree.trunk, step);
  for (const auto& box : world.boxes()) outline(points, box.shape, step);
  for (const auto& cylinder : world.cylinders()) ring(points, cylinder.shape, step);
  return points;
}

SceneGeometry sceneGeometry(const Scenario& scenario, const sim::World& world) {
  SceneGeometry scene;
  scene.obstacles = obstaclesOf(world);
  scene.footprint.length = scenario.robot_length;
  scene.footprint.width = scenario.robot_width;
  if (scenario.kind == ScenarioKind::kOrchardAvoidance) {
    scene.task_path = evaluation::Polyline(
        {{scenario.task.start_x, scenario.task.start_y},
         {scenario.task.start_x + scenario.task.length, scenario.task.start_y}});
  }
  return scene;
}

}  // namespace orchard_nav::runner
