#include "orchard_nav/sim/sim_yaml.hpp"

#include <stdexcept>

#include "yaml_section.hpp"

namespace orchard_nav::sim {
namespace {

using detail::YamlSection;

void readRows(YamlSection s, RowsDescription* r) {
  s.read("count", &r->count);
  s.read("spacing", &r->spacing);
  s.read("plant_spacing", &r->plant_spacing);
  s.read("length", &r->length);
  s.read("start_x", &r->start_x);
  s.read("first_row_y", &r->first_row_y);
  s.read("missing_probability", &r->missing_probability);
  s.finish();
}

void readTrees(YamlSection s, TreeDescription* t) {
  s.read("trunk_radius", &t->trunk_radius);
  s.read("trunk_radius_jitter", &t->trunk_radius_jitter);
  s.read("trunk_height", &t->trunk_height);
  s.read("trunk_height_jitter", &t->trunk_height_jitter);
  s.read("position_jitter", &t->position_jitter);
  s.read("canopy", &t->canopy);
  s.read("canopy_radius", &t->canopy_radius);
  s.read("canopy_radius_jitter", &t->canopy_radius_jitter);
  s.read("canopy_half_height", &t->canopy_half_height);
  s.read("canopy_half_height_jitter", &t->canopy_half_height_jitter);
  s.finish();
}

void readGround(YamlSection s, GroundDescription* g) {
  s.read("base_height", &g->base_height);
  s.read("slope_x", &g->slope_x);
  s.read("slope_y", &g->slope_y);
  s.read("amplitude", &g->amplitude);
  s.read("waves", &g->waves);
  s.read("wavelength_min", &g->wavelength_min);
  s.read("wavelength_max", &g->wavelength_max);
  s.finish();
}

BoxObstacleDescription readBox(YamlSection s) {
  BoxObstacleDescription b;
  s.read("name", &b.name);
  s.read("x", &b.x);
  s.read("y", &b.y);
  s.read("yaw", &b.yaw);
  s.read("length", &b.length);
  s.read("width", &b.width);
  s.read("height", &b.height);
  s.finish();
  return b;
}

CylinderObstacleDescription readCylinder(YamlSection s) {
  CylinderObstacleDescription c;
  s.read("name", &c.name);
  s.read("x", &c.x);
  s.read("y", &c.y);
  s.read("radius", &c.radius);
  s.read("height", &c.height);
  s.finish();
  return c;
}

void readVehicle(YamlSection s, TrackedVehicleParameters* v) {
  s.read("linear_time_constant", &v->linear_time_constant);
  s.read("angular_time_constant", &v->angular_time_constant);
  s.read("max_linear_acceleration", &v->max_linear_acceleration);
  s.read("max_angular_acceleration", &v->max_angular_acceleration);
  s.read("max_linear_speed", &v->max_linear_speed);
  s.read("max_reverse_speed", &v->max_reverse_speed);
  s.read("max_angular_speed", &v->max_angular_speed);
  s.read("longitudinal_slip", &v->longitudinal_slip);
  s.read("yaw_slip", &v->yaw_slip);
  s.read("slip_noise_stddev", &v->slip_noise_stddev);
  s.read("slip_noise_correlation_time", &v->slip_noise_correlation_time);
  s.read("lateral_slip_gain", &v->lateral_slip_gain);
  s.read("length", &v->length);
  s.read("width", &v->width);
  s.read("footprint_offset_x", &v->footprint_offset_x);
  s.finish();
}

void readLidar(YamlSection s, LidarParameters* l) {
  s.read("beams", &l->beams);
  s.read("columns", &l->columns);
  s.read("vertical_fov", &l->vertical_fov);
  s.read("rate", &l->rate);
  s.read("min_range", &l->min_range);
  s.read("max_range", &l->max_range);
  s.read("range_noise_stddev", &l->range_noise_stddev);
  s.read("mount_x", &l->mount_x);
  s.read("mount_y", &l->mount_y);
  s.read("mount_z", &l->mount_z);
  s.read("mount_roll", &l->mount_roll);
  s.read("mount_pitch", &l->mount_pitch);
  s.read("mount_yaw", &l->mount_yaw);
  s.read("frame_id", &l->frame_id);
  s.finish();
}

void readLocalisation(YamlSection s, LocalisationParameters* l) {
  s.read("position_stddev", &l->position_stddev);
  s.read("position_bias_stddev", &l->position_bias_stddev);
  s.read("position_bias_correlation_time", &l->position_bias_correlation_time);
  s.read("yaw_stddev", &l->yaw_stddev);
  s.read("linear_velocity_stddev", &l->linear_velocity_stddev);
  s.read("angular_velocity_stddev", &l->angular_velocity_stddev);
  s.finish();
}

}  // namespace

WorldDescription worldDescriptionFromYaml(const YAML::Node& node, const std::string& context,
                                          const WorldDescription& defaults) {
  WorldDescription w = defaults;
  YamlSection s(node, context);
  readRows(s.section("rows"), &w.rows);
  readTrees(s.section("trees"), &w.trees);
  readGround(s.section("ground"), &w.ground);
  std::optional<std::vector<YamlSection>> boxes = s.list("boxes");
  std::optional<std::vector<YamlSection>> cylinders = s.list("cylinders");
  s.finish();
  // A list given in the file replaces the default list rather than appending to it.
  if (boxes) {
    w.boxes.clear();
    for (YamlSection& b : *boxes) {
      w.boxes.push_back(readBox(std::move(b)));
    }
  }
  if (cylinders) {
    w.cylinders.clear();
    for (YamlSection& c : *cylinders) {
      w.cylinders.push_back(readCylinder(std::move(c)));
    }
  }
  try {
    w.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(context + ": " + e.what());
  }
  return w;
}

SimulatorParameters simulatorParametersFromYaml(const YAML::Node& node, const std::string& context,
                                                const SimulatorParameters& defaults) {
  SimulatorParameters p = defaults;
  YamlSection s(node, context);
  s.read("physics_dt", &p.physics_dt);
  s.read("localisation_rate", &p.localisation_rate);
  s.read("lidar_enabled", &p.lidar_enabled);
  s.read("follow_terrain", &p.follow_terrain);
  s.read("initial_x", &p.initial_x);
  s.read("initial_y", &p.initial_y);
  s.read("initial_yaw", &p.initial_yaw);
  readVehicle(s.section("vehicle"), &p.vehicle);
  readLidar(s.section("lidar"), &p.lidar);
  readLocalisation(s.section("localisation"), &p.localisation);
  s.finish();
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(context + ": " + e.what());
  }
  return p;
}

YAML::Node loadYamlFile(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::invalid_argument(path + ": cannot open the file");
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

}  // namespace orchard_nav::sim
