#include "orchard_nav/closed_loop/scenario_config.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "orchard_nav/controller/parameter_schema.hpp"
#include "orchard_nav/perception/parameter_schema.hpp"
#include "orchard_nav/planner/parameter_schema.hpp"
#include "orchard_nav/sim/sim_yaml.hpp"

namespace orchard_nav::closed_loop {
namespace {

/// Sets `key` = `text` in `values` through the row of `schema`; false when there is none.
/// @throws std::invalid_argument naming `where` when the text is not of the row's type or out
/// of its range.
template <class Struct>
bool setFromText(const parameters::Schema<Struct>& schema, Struct& values, const std::string& key,
                 const std::string& text, const std::string& where) {
  const auto* field = schema.find(key);
  if (field == nullptr) return false;
  const parameters::Value value = parameters::parse(field->type, where, text);
  if (const std::string refusal = field->refusal(value); !refusal.empty()) {
    throw std::invalid_argument(where + ": " + refusal + ", got " + text);
  }
  field->set(values, value);
  return true;
}

/// The track controller node's /local_plan settings that the closed loop acts out itself
/// (components::trackControllerSettingsSchema() holds the node's rows, with the same names and
/// ranges; the closed loop does not link the DDS node).
const parameters::Schema<ClosedLoopConfig>& planFollowingSchema() {
  using namespace orchard_nav::parameters;
  using C = ClosedLoopConfig;
  constexpr auto kRo = Mutability::kReadOnly;
  static const Schema<C> kSchema{
      "track_controller",
      {
          field<&C::local_plan_spacing>(
              "local_plan_spacing", "m", zeroOr(closed(0.05, 100)), kRo,
              "P2P modes on /local_plan: waypoints this far apart along the plan, 0 = every pose"),
          field<&C::control_on_plan>("control_on_plan", "", finite(), kRo,
                                     "act on a new /local_plan at once"),
      }};
  return kSchema;
}

/// One `nodes.<node>.<key>: text` override, by the ROS parameter name of the node's schema.
/// The closed loop steers along the planner's trajectory, so the track controller's
/// local_plan_mode / local_plan_lookahead (node parameters, not in the core's schema) set the
/// core's mode / lookahead_distance, and local_plan_spacing / control_on_plan the closed loop's
/// own (planFollowingSchema()).
bool applyOverride(ClosedLoopConfig& c, const std::string& node, const std::string& key,
                   const std::string& text, const std::string& where) {
  if (node == "planner")
    return setFromText(planner::parameterSchema(), c.planner, key, text, where);
  if (node == "perception") {
    return setFromText(perception::parameterSchema(), c.perception, key, text, where);
  }
  if (node == "track_controller") {
    const auto& schema = controller::parameterSchema();
    if (key == "local_plan_mode") return setFromText(schema, c.controller, "mode", text, where);
    if (key == "local_plan_lookahead") {
      return setFromText(schema, c.controller, "lookahead_distance", text, where);
    }
    if (setFromText(planFollowingSchema(), c, key, text, where)) return true;
    return setFromText(schema, c.controller, key, text, where);
  }
  return false;
}

}  // namespace

ClosedLoopConfig configFromScenario(const runner::Scenario& s, int trial,
                                    const std::string& variant) {
  if (s.kind != runner::ScenarioKind::kOrchardAvoidance) {
    throw std::invalid_argument(s.file + ": the closed loop runs orchard_avoidance scenarios only");
  }
  ClosedLoopConfig c;
  c.world = s.world;
  c.world_seed = static_cast<std::uint64_t>(s.world_seed);
  c.seed = static_cast<std::uint64_t>(runner::trialSeed(s, trial));
  c.sim = sim::simulatorParametersFromYaml(s.sim_yaml, "sim");
  c.sim.vehicle.length = s.robot_length;
  c.sim.vehicle.width = s.robot_width;
  c.sim.initial_x = s.task.start_x;
  c.sim.initial_y = s.task.start_y;
  c.sim.initial_yaw = 0.0;
  c.planner.robot_length = s.robot_length;
  c.planner.robot_width = s.robot_width;
  c.planner.nominal_speed = s.task.speed;
  // The closed loop follows only the planner's trajectory: the node's /local_plan steering
  // (track_controller local_plan_mode / local_plan_lookahead defaults).
  c.controller.mode = controller::Mode::kPurePursuit;
  c.controller.lookahead_distance = 0.8;
  // As params/perception.yaml: the simulator's sensor frame and mounting (the core's defaults
  // are those of a generic robot).
  c.perception.sensor_frame = c.sim.lidar.frame_id;
  c.perception.mounting.x = c.sim.lidar.mount_x;
  c.perception.mounting.y = c.sim.lidar.mount_y;
  c.perception.mounting.z = c.sim.lidar.mount_z;
  c.perception.mounting.roll = c.sim.lidar.mount_roll;
  c.perception.mounting.pitch = c.sim.lidar.mount_pitch;
  c.perception.mounting.yaw = c.sim.lidar.mount_yaw;
  c.planner.sensor_x = c.sim.lidar.mount_x;  // the rays of the planner's fused map
  c.planner.sensor_y = c.sim.lidar.mount_y;
  c.planner.sensor_z = c.sim.lidar.mount_z;
  const int points = std::max(2, static_cast<int>(std::ceil(s.task.length / s.task.spacing)) + 1);
  for (int i = 0; i < points; ++i) {
    const double along = s.task.length * i / (points - 1);
    c.task_path.emplace_back(s.task.start_x + along, s.task.start_y);
  }
  c.timeout = s.timeout;
  c.goal_tolerance = s.goal_tolerance;
  auto apply = [&](const runner::NodeOverrides& all, const std::string& path) {
    for (const auto& [node, overrides] : all) {
      for (const auto& [key, value] : overrides) {
        const std::string where = s.file + ": " + path + "." + node + "." + key;
        if (!applyOverride(c, node, key, value, where)) {
          throw std::invalid_argument(where +
                                      ": not supported by the closed loop (it maps the parameters "
                                      "of the planner, perception and track controller schemas)");
        }
      }
    }
  };
  apply(s.node_parameters, "nodes");
  if (!variant.empty()) {
    const auto it =
        std::find_if(s.variants.begin(), s.variants.end(),
                     [&](const runner::ScenarioVariant& v) { return v.name == variant; });
    if (it == s.variants.end()) {
      throw std::invalid_argument(s.file + ": no variant named '" + variant + "'");
    }
    apply(it->node_parameters, "variants." + variant + ".nodes");
  }
  c.validate();
  return c;
}

}  // namespace orchard_nav::closed_loop
