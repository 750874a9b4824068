// Reading the simulator's world and parameters from YAML (scenario files, params/sim.yaml).
//
// Keys are the struct field names. Nested sections are maps (`rows: {spacing: 4.5}`) or
// dotted keys (`rows.spacing: 4.5`, as ROS 2 flattens parameters); both may be mixed. A key
// that is absent keeps the value of `defaults`. Unknown keys, wrong types (a string where a
// number is expected, 1.5 for an integer, a map for a scalar) and invalid values are errors:
// std::invalid_argument naming the full key path and what was expected, e.g.
//   "world.rows.count: expected an integer, got '1.5'"
//   "sim: unknown key 'vehicle.max_speed' (expected one of: linear_time_constant, …)".
//
// World layout:
//   rows:      {count, spacing, plant_spacing, length, start_x, first_row_y, missing_probability}
//   trees:     {trunk_radius, trunk_radius_jitter, trunk_height, trunk_height_jitter,
//               position_jitter, canopy, canopy_radius, canopy_radius_jitter,
//               canopy_half_height, canopy_half_height_jitter}
//   ground:    {base_height, slope_x, slope_y, amplitude, waves, wavelength_min, wavelength_max}
//   boxes:     [{name, x, y, yaw, length, width, height}, …]
//   cylinders: [{name, x, y, radius, height}, …]
// Simulator layout: physics_dt, localisation_rate, lidar_enabled, follow_terrain, initial_x,
//   initial_y, initial_yaw, localisation_profile (gnss | rtk: the base values of the
//   localisation section, localisationProfile(); fields given there override them), and
//   sections vehicle, lidar, localisation with the fields of TrackedVehicleParameters,
//   LidarParameters and LocalisationParameters.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "orchard_nav/sim/simulator.hpp"
#include "orchard_nav/sim/world_description.hpp"

namespace orchard_nav::sim {

/// The world described by `node` (a map, or null for all defaults), validated.
/// @param context the key path of `node` used in messages, e.g. "world".
WorldDescription worldDescriptionFromYaml(const YAML::Node& node,
                                          const std::string& context = "world",
                                          const WorldDescription& defaults = {});

/// The simulator parameters described by `node` (a map, or null for all defaults), validated.
SimulatorParameters simulatorParametersFromYaml(const YAML::Node& node,
                                                const std::string& context = "sim",
                                                const SimulatorParameters& defaults = {});

/// The same layout written out (every field, nested maps), e.g. to record the configuration
/// of a trial; worldDescriptionFromYaml(toYaml(w)) == w, doubles round-trip exactly.
YAML::Node toYaml(const WorldDescription& description);
YAML::Node toYaml(const SimulatorParameters& parameters);

/// Parses a YAML file; throws std::invalid_argument naming the file (and the line of a
/// syntax error) when it cannot be read or parsed.
YAML::Node loadYamlFile(const std::string& path);

}  // namespace orchard_nav::sim
