#include "orchard_nav/closed_loop/scenario_config.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>

#include "orchard_nav/sim/sim_yaml.hpp"

namespace orchard_nav::closed_loop {
namespace {

double toNumber(const std::string& key, const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size()) {
    throw std::invalid_argument(key + ": expected a number, got '" + text + "'");
  }
  return value;
}

using Setter = std::function<void(ClosedLoopConfig&, const std::string& key, const std::string&)>;

Setter number(double perception::Parameters::*member) {
  return [member](ClosedLoopConfig& c, const std::string& k, const std::string& v) {
    c.perception.*member = toNumber(k, v);
  };
}

Setter crop(double perception::AxisBox::*member) {
  return [member](ClosedLoopConfig& c, const std::string& k, const std::string& v) {
    c.perception.crop.*member = toNumber(k, v);
  };
}

Setter planner(double planner::Parameters::*member) {
  return [member](ClosedLoopConfig& c, const std::string& k, const std::string& v) {
    c.planner.*member = toNumber(k, v);
  };
}

Setter plannerFlag(bool planner::Parameters::*member) {
  return [member](ClosedLoopConfig& c, const std::string& k, const std::string& v) {
    if (v != "true" && v != "false") throw std::invalid_argument(k + ": expected true or false");
    c.planner.*member = v == "true";
  };
}

Setter controllerNumber(double controller::Parameters::*member) {
  return [member](ClosedLoopConfig& c, const std::string& k, const std::string& v) {
    c.controller.*member = toNumber(k, v);
  };
}

/// The overrides the closed loop understands, per node, by ROS parameter name.
const std::map<std::string, std::map<std::string, Setter>>& knownOverrides() {
  static const std::map<std::string, std::map<std::string, Setter>> table{
      {"perception",
       {{"crop.min_x", crop(&perception::AxisBox::min_x)},
        {"crop.max_x", crop(&perception::AxisBox::max_x)},
        {"crop.min_y", crop(&perception::AxisBox::min_y)},
        {"crop.max_y", crop(&perception::AxisBox::max_y)},
        {"crop.min_z", crop(&perception::AxisBox::min_z)},
        {"crop.max_z", crop(&perception::AxisBox::max_z)},
        {"voxel_size", number(&perception::Parameters::voxel_size)},
        {"outlier_radius", number(&perception::Parameters::outlier_radius)}}},
      {"planner",
       {{"safety_buffer", planner(&planner::Parameters::safety_buffer)},
        {"horizon", planner(&planner::Parameters::horizon)},
        {"knot_interval", planner(&planner::Parameters::knot_interval)},
        {"lambda_smoothness", planner(&planner::Parameters::lambda_smoothness)},
        {"lambda_collision", planner(&planner::Parameters::lambda_collision)},
        {"lambda_feasibility", planner(&planner::Parameters::lambda_feasibility)},
        {"lambda_path", planner(&planner::Parameters::lambda_path)},
        {"lambda_clearance", planner(&planner::Parameters::lambda_clearance)},
        {"clearance_margin", planner(&planner::Parameters::clearance_margin)},
        {"astar_resolution", planner(&planner::Parameters::astar_resolution)},
        {"rejoin_blend", plannerFlag(&planner::Parameters::rejoin_blend)},
        {"rejoin_length_per_offset", planner(&planner::Parameters::rejoin_length_per_offset)},
        {"free_start_acceleration", plannerFlag(&planner::Parameters::free_start_acceleration)},
        {"start_from_previous_plan", plannerFlag(&planner::Parameters::start_from_previous_plan)},
        {"start_speed_recovery", plannerFlag(&planner::Parameters::start_speed_recovery)},
        {"retry_push_anchors", plannerFlag(&planner::Parameters::retry_push_anchors)},
        {"astar_two_tier", plannerFlag(&planner::Parameters::astar_two_tier)},
        {"astar_side_hysteresis", plannerFlag(&planner::Parameters::astar_side_hysteresis)},
        {"brake_before_collision", plannerFlag(&planner::Parameters::brake_before_collision)}}},
      {"track_controller",
       {{"local_plan_mode",
         [](ClosedLoopConfig& c, const std::string&, const std::string& v) {
           c.controller.mode = controller::modeFromString(v);
         }},
        {"local_plan_lookahead", controllerNumber(&controller::Parameters::lookahead_distance)},
        {"control_on_plan",
         [](ClosedLoopConfig& c, const std::string& k, const std::string& v) {
           if (v != "true" && v != "false")
             throw std::invalid_argument(k + ": expected true or false");
           c.control_on_plan = v == "true";
         }},
        {"local_plan_spacing", [](ClosedLoopConfig& c, const std::string& k,
                                  const std::string& v) { c.local_plan_spacing = toNumber(k, v); }},
        {"tangent_blending_radius",
         controllerNumber(&controller::Parameters::tangent_blending_radius)},
        {"reach_radius", controllerNumber(&controller::Parameters::reach_radius)}}},
      {"sim", {}},
  };
  return table;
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
  const auto& known = knownOverrides();
  auto apply = [&](const runner::NodeOverrides& all, const std::string& path) {
    for (const auto& [node, overrides] : all) {
      const auto table = known.find(node);
      for (const auto& [key, value] : overrides) {
        const std::string where = path + "." + node + "." + key;
        if (table == known.end() || table->second.count(key) == 0) {
          throw std::invalid_argument(s.file + ": " + where +
                                      ": not supported by the closed loop (it maps only the core "
                                      "parameters listed in closed_loop/scenario_config.cpp)");
        }
        table->second.at(key)(c, where, value);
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
