// Hand-made scenes shared by the sim tests and benchmark.
#pragma once

#include <utility>
#include <vector>

#include "orchard_nav/sim/world.hpp"

namespace orchard_nav::sim::testing {

/// Flat ground far below everything, so no beam within a LiDAR's range reaches it.
inline HeightField farGround() { return HeightField(-5000.0, 0.0, 0.0, {}); }

/// A world with only the given boxes and cylinders, over far-away ground.
inline World sceneWith(std::vector<OrientedBox> boxes, std::vector<VerticalCylinder> cylinders,
                       HeightField ground = farGround()) {
  std::vector<NamedBox> named_boxes;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    named_boxes.push_back({"box_" + std::to_string(i), boxes[i]});
  }
  std::vector<NamedCylinder> named_cylinders;
  for (std::size_t i = 0; i < cylinders.size(); ++i) {
    named_cylinders.push_back({"cylinder_" + std::to_string(i), cylinders[i]});
  }
  return World(std::move(ground), {}, std::move(named_boxes), std::move(named_cylinders));
}

/// The default orchard (two rows bounding an alley on y = 0) with `rows` rows of 60 m and one
/// box obstacle in the alley, as the benchmark and the world tests use it.
inline WorldDescription orchardDescription(int rows = 4) {
  WorldDescription d;
  d.rows.count = rows;
  d.rows.length = 60.0;
  d.rows.first_row_y = -2.25 - 4.5 * (rows / 2 - 1);
  BoxObstacleDescription box;
  box.name = "crate";
  box.x = 8.0;
  box.length = 0.6;
  box.width = 0.8;
  box.height = 0.8;
  d.boxes.push_back(box);
  return d;
}

}  // namespace orchard_nav::sim::testing
