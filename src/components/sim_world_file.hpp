// Reading the sim node's world file: the world and the simulator's models from a scenario or
// world YAML, with the sim core's strict loader (sim/sim_yaml.hpp).
//
// File layout (other top-level keys belong to the scenario runner and are not read here):
//   world: {rows: …, trees: …, ground: …, boxes: […], cylinders: […]}   WorldDescription
//   sim:   {follow_terrain, vehicle: …, lidar: …, localisation: …}      SimulatorParameters
// At least one of the two must be present. The keys the node sets from its own parameters
// (physics_dt, localisation_rate, lidar_enabled, initial_x/y/yaw, lidar.columns) are errors in
// `sim:`, so that a value in the file is never silently overridden.
#pragma once

#include <string>

#include "orchard_nav/sim/simulator.hpp"
#include "orchard_nav/sim/world_description.hpp"

namespace orchard_nav::components {

struct SimWorldFile {
  sim::WorldDescription world;
  sim::SimulatorParameters simulator;
};

/// The core's defaults for an empty path, else the file's `world` and `sim` sections over the
/// defaults, validated.
/// @throws std::invalid_argument naming the file and the key path for an unreadable file, a
/// syntax error, an unknown key, a wrong type, an invalid value or a node-owned key.
SimWorldFile loadSimWorldFile(const std::string& path);

}  // namespace orchard_nav::components
