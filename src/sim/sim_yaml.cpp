#include "orchard_nav/sim/sim_yaml.hpp"

#include <stdexcept>

#include "yaml_section.hpp"

namespace orchard_nav::sim {
namespace {

using detail::YamlSection;

// One field list per struct (visit) drives both directions: Reader fills a struct from a
// strict YamlSection, Writer builds a YAML node from a struct, so the two cannot drift apart.

template <class Io>
void visit(Io& io, RowsDescription& v) {
  io.field("count", v.count);
  io.field("spacing", v.spacing);
  io.field("plant_spacing", v.plant_spacing);
  io.field("length", v.length);
  io.field("start_x", v.start_x);
  io.field("first_row_y", v.first_row_y);
  io.field("missing_probability", v.missing_probability);
}

template <class Io>
void visit(Io& io, TreeDescription& v) {
  io.field("trunk_radius", v.trunk_radius);
  io.field("trunk_radius_jitter", v.trunk_radius_jitter);
  io.field("trunk_height", v.trunk_height);
  io.field("trunk_height_jitter", v.trunk_height_jitter);
  io.field("position_jitter", v.position_jitter);
  io.field("canopy", v.canopy);
  io.field("canopy_radius", v.canopy_radius);
  io.field("canopy_radius_jitter", v.canopy_radius_jitter);
  io.field("canopy_half_height", v.canopy_half_height);
  io.field("canopy_half_height_jitter", v.canopy_half_height_jitter);
}

template <class Io>
void visit(Io& io, GroundDescription& v) {
  io.field("base_height", v.base_height);
  io.field("slope_x", v.slope_x);
  io.field("slope_y", v.slope_y);
  io.field("amplitude", v.amplitude);
  io.field("waves", v.waves);
  io.field("wavelength_min", v.wavelength_min);
  io.field("wavelength_max", v.wavelength_max);
}

template <class Io>
void visit(Io& io, BoxObstacleDescription& v) {
  io.field("name", v.name);
  io.field("x", v.x);
  io.field("y", v.y);
  io.field("yaw", v.yaw);
  io.field("length", v.length);
  io.field("width", v.width);
  io.field("height", v.height);
}

template <class Io>
void visit(Io& io, CylinderObstacleDescription& v) {
  io.field("name", v.name);
  io.field("x", v.x);
  io.field("y", v.y);
  io.field("radius", v.radius);
  io.field("height", v.height);
}

template <class Io>
void visit(Io& io, TrackedVehicleParameters& v) {
  io.field("linear_time_constant", v.linear_time_constant);
  io.field("angular_time_constant", v.angular_time_constant);
  io.field("max_linear_acceleration", v.max_linear_acceleration);
  io.field("max_angular_acceleration", v.max_angular_acceleration);
  io.field("max_linear_speed", v.max_linear_speed);
  io.field("max_reverse_speed", v.max_reverse_speed);
  io.field("max_angular_speed", v.max_angular_speed);
  io.field("longitudinal_slip", v.longitudinal_slip);
  io.field("yaw_slip", v.yaw_slip);
  io.field("slip_noise_stddev", v.slip_noise_stddev);
  io.field("slip_noise_correlation_time", v.slip_noise_correlation_time);
  io.field("lateral_slip_gain", v.lateral_slip_gain);
  io.field("length", v.length);
  io.field("width", v.width);
  io.field("footprint_offset_x", v.footprint_offset_x);
}

template <class Io>
void visit(Io& io, LidarParameters& v) {
  io.field("beams", v.beams);
  io.field("columns", v.columns);
  io.field("vertical_fov", v.vertical_fov);
  io.field("rate", v.rate);
  io.field("min_range", v.min_range);
  io.field("max_range", v.max_range);
  io.field("range_noise_stddev", v.range_noise_stddev);
  io.field("canopy_penetration_mean", v.canopy_penetration_mean);
  io.field("mount_x", v.mount_x);
  io.field("mount_y", v.mount_y);
  io.field("mount_z", v.mount_z);
  io.field("mount_roll", v.mount_roll);
  io.field("mount_pitch", v.mount_pitch);
  io.field("mount_yaw", v.mount_yaw);
  io.field("frame_id", v.frame_id);
  io.field("motion_distortion", v.motion_distortion);
}

template <class Io>
void visit(Io& io, LocalisationParameters& v) {
  io.field("position_stddev", v.position_stddev);
  io.field("position_bias_stddev", v.position_bias_stddev);
  io.field("position_bias_correlation_time", v.position_bias_correlation_time);
  io.field("yaw_stddev", v.yaw_stddev);
  io.field("linear_velocity_stddev", v.linear_velocity_stddev);
  io.field("angular_velocity_stddev", v.angular_velocity_stddev);
}

template <class Io>
void visit(Io& io, WorldDescription& v) {
  io.section("rows", v.rows);
  io.section("trees", v.trees);
  io.section("ground", v.ground);
  io.list("boxes", v.boxes);
  io.list("cylinders", v.cylinders);
}

template <class Io>
void visit(Io& io, SimulatorParameters& v) {
  io.field("physics_dt", v.physics_dt);
  io.field("localisation_rate", v.localisation_rate);
  io.field("lidar_enabled", v.lidar_enabled);
  io.field("follow_terrain", v.follow_terrain);
  io.field("initial_x", v.initial_x);
  io.field("initial_y", v.initial_y);
  io.field("initial_yaw", v.initial_yaw);
  io.field("localisation_profile", v.localisation_profile);
  io.section("vehicle", v.vehicle);
  io.section("lidar", v.lidar);
  io.section("localisation", v.localisation);
}

LocalisationProfile profileFromYaml(const std::string& name, const std::string& context) {
  try {
    return localisationProfileFromString(name);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument(context + ".localisation_profile: expected gnss or rtk, got '" +
                                name + "'");
  }
}

struct Reader {
  YamlSection s;
  std::string context;

  void field(const char* key, LocalisationProfile& value) {
    std::string name = toString(value);
    s.read(key, &name);
    value = profileFromYaml(name, context);
  }

  template <class T>
  void field(const char* key, T& value) {
    s.read(key, &value);
  }
  template <class S>
  void section(const char* key, S& value) {
    Reader sub{s.section(key), context};
    visit(sub, value);
    sub.s.finish();
  }
  // A list given in the file replaces the default list rather than appending to it.
  template <class E>
  void list(const char* key, std::vector<E>& values) {
    std::optional<std::vector<YamlSection>> items = s.list(key);
    if (!items) {
      return;
    }
    values.clear();
    for (YamlSection& item : *items) {
      Reader element{std::move(item), context};
      E value;
      visit(element, value);
      element.s.finish();
      values.push_back(std::move(value));
    }
  }
};

struct Writer {
  YAML::Node node{YAML::NodeType::Map};

  void field(const char* key, const LocalisationProfile& value) { node[key] = toString(value); }

  template <class T>
  void field(const char* key, const T& value) {
    node[key] = value;
  }
  template <class S>
  void section(const char* key, S& value) {
    Writer sub;
    visit(sub, value);
    node[key] = sub.node;
  }
  template <class E>
  void list(const char* key, std::vector<E>& values) {
    YAML::Node sequence(YAML::NodeType::Sequence);
    for (E& value : values) {
      Writer element;
      visit(element, value);
      sequence.push_back(element.node);
    }
    node[key] = sequence;
  }
};

template <class P>
P fromYaml(const YAML::Node& node, const std::string& context, const P& defaults) {
  P value = defaults;
  Reader reader{YamlSection(node, context), context};
  visit(reader, value);
  reader.s.finish();
  try {
    value.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(context + ": " + e.what());
  }
  return value;
}

template <class P>
YAML::Node toYamlNode(P value) {
  Writer writer;
  visit(writer, value);
  return writer.node;
}

}  // namespace

WorldDescription worldDescriptionFromYaml(const YAML::Node& node, const std::string& context,
                                          const WorldDescription& defaults) {
  return fromYaml(node, context, defaults);
}

SimulatorParameters simulatorParametersFromYaml(const YAML::Node& node, const std::string& context,
                                                const SimulatorParameters& defaults) {
  // The profile gives the localisation section its base values, before its own fields.
  const bool has_profile = node && node.IsMap() && node["localisation_profile"] &&
                           node["localisation_profile"].IsScalar();
  if (!has_profile) return fromYaml(node, context, defaults);
  SimulatorParameters base = defaults;
  base.localisation_profile = profileFromYaml(node["localisation_profile"].Scalar(), context);
  base.localisation = localisationProfile(base.localisation_profile);
  return fromYaml(node, context, base);
}

YAML::Node toYaml(const WorldDescription& description) { return toYamlNode(description); }

YAML::Node toYaml(const SimulatorParameters& parameters) { return toYamlNode(parameters); }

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
