#include "sim_world_file.hpp"

#include <stdexcept>

#include "orchard_nav/sim/sim_yaml.hpp"

namespace orchard_nav::components {
namespace {

// Reads `sim:` twice, over two sets of defaults that differ in every node-owned field: a
// field that comes out equal both times was given by the file. This catches nested
// (`lidar: {columns: …}`) and dotted (`lidar.columns: …`) spellings alike.
void rejectNodeOwnedKeys(const YAML::Node& node, const std::string& context) {
  const sim::SimulatorParameters a;
  sim::SimulatorParameters b = a;
  b.physics_dt = a.physics_dt * 0.5;
  b.localisation_rate = a.localisation_rate + 1.0;
  b.lidar_enabled = !a.lidar_enabled;
  b.initial_x = a.initial_x + 1.0;
  b.initial_y = a.initial_y + 1.0;
  b.initial_yaw = a.initial_yaw + 0.5;
  b.lidar.columns = a.lidar.columns == 1024 ? 2048 : 1024;
  const sim::SimulatorParameters from_a = sim::simulatorParametersFromYaml(node, context, a);
  const sim::SimulatorParameters from_b = sim::simulatorParametersFromYaml(node, context, b);
  const auto owned = [&context](const char* key, const char* parameter) {
    throw std::invalid_argument(context + "." + key + ": set by the node parameter '" + parameter +
                                "', not in the world file");
  };
  if (from_a.physics_dt == from_b.physics_dt) owned("physics_dt", "physics_dt");
  if (from_a.localisation_rate == from_b.localisation_rate) {
    owned("localisation_rate", "odom_rate_hz");
  }
  if (from_a.lidar_enabled == from_b.lidar_enabled) owned("lidar_enabled", "lidar_enabled");
  if (from_a.initial_x == from_b.initial_x) owned("initial_x", "initial_pose");
  if (from_a.initial_y == from_b.initial_y) owned("initial_y", "initial_pose");
  if (from_a.initial_yaw == from_b.initial_yaw) owned("initial_yaw", "initial_pose");
  if (from_a.lidar.columns == from_b.lidar.columns) owned("lidar.columns", "lidar_columns");
}

}  // namespace

SimWorldFile loadSimWorldFile(const std::string& path) {
  SimWorldFile out;
  if (path.empty()) return out;
  const YAML::Node root = sim::loadYamlFile(path);
  try {
    if (!root.IsMap()) throw std::invalid_argument("expected a map with 'world' and/or 'sim'");
    const YAML::Node world = root["world"];
    const YAML::Node simulator = root["sim"];
    if (!world && !simulator) {
      throw std::invalid_argument("neither a 'world' nor a 'sim' section");
    }
    if (world) out.world = sim::worldDescriptionFromYaml(world, "world");
    if (simulator) {
      rejectNodeOwnedKeys(simulator, "sim");
      out.simulator = sim::simulatorParametersFromYaml(simulator, "sim");
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  return out;
}

}  // namespace orchard_nav::components
