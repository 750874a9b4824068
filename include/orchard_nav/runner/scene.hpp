// The trial's world as the evaluation and the oracle obstacle cloud see it: built by the sim
// core from the scenario's world section and world seed, so the trunks are exactly the sim's.
#pragma once

#include <optional>
#include <vector>

#include "orchard_nav/evaluation/clearance.hpp"
#include "orchard_nav/evaluation/polyline.hpp"
#include "orchard_nav/runner/scenario.hpp"
#include "orchard_nav/runner/trial.hpp"
#include "orchard_nav/sim/world.hpp"

namespace orchard_nav::runner {

/// Trunks, boxes and cylinders of `world` as evaluation obstacles (footprint view, 2D).
evaluation::Obstacles obstaclesOf(const sim::World& world);

/// Points on the trunks, boxes and cylinders every `step` [m] around their outline, at heights
/// 0.3 m and 0.6 m above z_min (below any canopy; the planner's obstacles are what a LiDAR
/// would see of them at that height). Canopies are left out.
std::vector<CloudPoint> oracleCloud(const sim::World& world, double step = 0.05);

/// What every trial of a scenario is evaluated against.
struct SceneGeometry {
  evaluation::Obstacles obstacles;  ///< trunks, boxes, cylinders of the (seeded) world
  evaluation::Footprint footprint;
  std::optional<evaluation::Polyline> task_path;  ///< orchard_avoidance
};

SceneGeometry sceneGeometry(const Scenario& scenario, const sim::World& world);

}  // namespace orchard_nav::runner
