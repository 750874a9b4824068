// The YAML loaders: values land in the right fields, defaults stay, and unknown keys, wrong
// types and invalid values are errors naming the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "orchard_nav/sim/sim_yaml.hpp"

namespace orchard_nav::sim {
namespace {

// Runs f and returns the std::invalid_argument message ("" if nothing was thrown).
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(SimYaml, WorldValuesAndDefaults) {
  const YAML::Node node = YAML::Load(R"(
rows: {count: 3, spacing: 4.0}
rows.length: 12.5
trees:
  canopy: false
ground: {amplitude: 0.02, waves: 2}
boxes:
  - {name: crate, x: 8, y: 0.2, yaw: 0.1, length: 0.6, width: 0.8, height: 0.9}
cylinders:
  - {x: 12, y: -0.5, radius: 0.3}
)");
  const WorldDescription w = worldDescriptionFromYaml(node);
  EXPECT_EQ(w.rows.count, 3);
  EXPECT_DOUBLE_EQ(w.rows.spacing, 4.0);
  EXPECT_DOUBLE_EQ(w.rows.length, 12.5);
  EXPECT_DOUBLE_EQ(w.rows.plant_spacing, 1.5);  // default kept
  EXPECT_FALSE(w.trees.canopy);
  EXPECT_EQ(w.ground.waves, 2);
  ASSERT_EQ(w.boxes.size(), 1u);
  EXPECT_EQ(w.boxes[0].name, "crate");
  EXPECT_DOUBLE_EQ(w.boxes[0].height, 0.9);
  ASSERT_EQ(w.cylinders.size(), 1u);
  EXPECT_DOUBLE_EQ(w.cylinders[0].radius, 0.3);
  EXPECT_DOUBLE_EQ(w.cylinders[0].height, 1.0);  // default kept
  // Null or missing: all defaults.
  EXPECT_EQ(worldDescriptionFromYaml(YAML::Node()).rows.count, WorldDescription{}.rows.count);
}

TEST(SimYaml, SimulatorValuesNestedAndDotted) {
  const YAML::Node node = YAML::Load(R"(
physics_dt: 0.005
lidar_enabled: false
vehicle: {max_linear_speed: 0.8, length: 1.1}
vehicle.width: 0.7
lidar: {columns: 2048, range_noise_stddev: 0.01, frame_id: os_lidar}
localisation.yaw_stddev: 0.004
)");
  const SimulatorParameters p = simulatorParametersFromYaml(node);
  EXPECT_DOUBLE_EQ(p.physics_dt, 0.005);
  EXPECT_FALSE(p.lidar_enabled);
  EXPECT_DOUBLE_EQ(p.vehicle.max_linear_speed, 0.8);
  EXPECT_DOUBLE_EQ(p.vehicle.length, 1.1);
  EXPECT_DOUBLE_EQ(p.vehicle.width, 0.7);
  EXPECT_EQ(p.lidar.columns, 2048);
  EXPECT_EQ(p.lidar.beams, 64);  // default kept
  EXPECT_EQ(p.lidar.frame_id, "os_lidar");
  EXPECT_DOUBLE_EQ(p.localisation.yaw_stddev, 0.004);
}

TEST(SimYaml, UnknownKeysAreErrorsWithTheirPath) {
  std::string e = errorOf([] { worldDescriptionFromYaml(YAML::Load("rows: {spcing: 4.5}")); });
  EXPECT_TRUE(contains(e, "world.rows")) << e;
  EXPECT_TRUE(contains(e, "unknown key 'spcing'")) << e;
  EXPECT_TRUE(contains(e, "spacing")) << e;  // the list of accepted keys
  e = errorOf([] { simulatorParametersFromYaml(YAML::Load("vehicle.max_speed: 1.0")); });
  EXPECT_TRUE(contains(e, "sim.vehicle: unknown key 'max_speed'")) << e;
  e = errorOf([] { simulatorParametersFromYaml(YAML::Load("lidar_rate: 10")); });
  EXPECT_TRUE(contains(e, "unknown key 'lidar_rate'")) << e;
  e = errorOf([] { worldDescriptionFromYaml(YAML::Load("boxes: [{x: 1, colour: red}]")); });
  EXPECT_TRUE(contains(e, "world.boxes[0]: unknown key 'colour'")) << e;
}

TEST(SimYaml, WrongTypesAreErrorsSayingWhatWasExpected) {
  std::string e = errorOf([] { worldDescriptionFromYaml(YAML::Load("rows: {count: 1.5}")); });
  EXPECT_TRUE(contains(e, "world.rows.count: expected an integer, got '1.5'")) << e;
  e = errorOf([] { worldDescriptionFromYaml(YAML::Load("rows: {spacing: wide}")); });
  EXPECT_TRUE(contains(e, "world.rows.spacing: expected a finite number, got 'wide'")) << e;
  e = errorOf([] { worldDescriptionFromYaml(YAML::Load("rows: {spacing: [1, 2]}")); });
  EXPECT_TRUE(contains(e, "world.rows.spacing: expected a finite number, got a list")) << e;
  e = errorOf([] { worldDescriptionFromYaml(YAML::Load("trees: {canopy: maybe}")); });
  EXPECT_TRUE(contains(e, "world.trees.canopy: expected true or false")) << e;
  e = errorOf([] { worldDescriptionFromYaml(YAML::Load("rows: 3")); });
  EXPECT_TRUE(contains(e, "world.rows: expected a map")) << e;
  e = errorOf([] { worldDescriptionFromYaml(YAML::Load("boxes: {x: 1}")); });
  EXPECT_TRUE(contains(e, "world.boxes: expected a list")) << e;
  e = errorOf([] { worldDescriptionFromYaml(YAML::Load("boxes: [3]")); });
  EXPECT_TRUE(contains(e, "world.boxes[0]: expected a map")) << e;
  e = errorOf([] { simulatorParametersFromYaml(YAML::Load("physics_dt: .nan")); });
  EXPECT_TRUE(contains(e, "sim.physics_dt: expected a finite number")) << e;
  e = errorOf([] { worldDescriptionFromYaml(YAML::Load("rows: {count: 99999999999}")); });
  EXPECT_TRUE(contains(e, "world.rows.count: expected an integer")) << e;
  e = errorOf([] { worldDescriptionFromYaml(YAML::Load("boxes: [{x: 1e400}]")); });
  EXPECT_TRUE(contains(e, "world.boxes[0].x: expected a finite number")) << e;
  e = errorOf([] { simulatorParametersFromYaml(YAML::Load("[1, 2]")); });
  EXPECT_TRUE(contains(e, "sim: expected a map")) << e;
}

TEST(SimYaml, InvalidValuesAreErrorsNamingTheField) {
  std::string e = errorOf([] { worldDescriptionFromYaml(YAML::Load("rows: {spacing: -4.5}")); });
  EXPECT_TRUE(contains(e, "rows.spacing")) << e;
  e = errorOf([] { simulatorParametersFromYaml(YAML::Load("lidar: {columns: 3}")); });
  EXPECT_TRUE(contains(e, "lidar.columns")) << e;
  e = errorOf(
      [] { simulatorParametersFromYaml(YAML::Load("vehicle: {length: 1}\nvehicle.length: 2")); });
  EXPECT_TRUE(contains(e, "sim.vehicle.length: given more than once")) << e;
}

std::string emitted(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return out.c_str();
}

// Every key path of a node ("lidar.beams", "boxes", …), to compare layouts.
void keyPaths(const YAML::Node& node, const std::string& prefix, std::vector<std::string>* out) {
  for (const auto& kv : node) {
    const std::string path = prefix + kv.first.Scalar();
    out->push_back(path);
    if (kv.second.IsMap()) {
      keyPaths(kv.second, path + ".", out);
    }
  }
}

std::vector<std::string> sortedKeyPaths(const YAML::Node& node) {
  std::vector<std::string> paths;
  keyPaths(node, "", &paths);
  std::sort(paths.begin(), paths.end());
  return paths;
}

TEST(SimYaml, DefaultFilesListEveryKeyWithItsDefault) {
  const std::string dir = ORCHARD_NAV_SIM_TEST_DATA;
  const YAML::Node sim_file = loadYamlFile(dir + "/sim_parameters_defaults.yaml");
  const YAML::Node world_file = loadYamlFile(dir + "/world_defaults.yaml");
  // Same values as the struct defaults…
  EXPECT_EQ(emitted(toYaml(simulatorParametersFromYaml(sim_file))),
            emitted(toYaml(SimulatorParameters{})));
  EXPECT_EQ(emitted(toYaml(worldDescriptionFromYaml(world_file))),
            emitted(toYaml(WorldDescription{})));
  // …and every key the loader knows is in the files.
  EXPECT_EQ(sortedKeyPaths(sim_file), sortedKeyPaths(toYaml(SimulatorParameters{})));
  EXPECT_EQ(sortedKeyPaths(world_file), sortedKeyPaths(toYaml(WorldDescription{})));
}

TEST(SimYaml, WrittenParametersReadBackUnchanged) {
  SimulatorParameters p;
  p.physics_dt = 0.1 / 3.0;  // not a short decimal: needs full precision
  p.lidar.columns = 2048;
  p.lidar.frame_id = "os_lidar";
  p.follow_terrain = false;
  p.vehicle.yaw_slip = 0.123456789012345;
  const SimulatorParameters back = simulatorParametersFromYaml(toYaml(p));
  EXPECT_EQ(back.physics_dt, p.physics_dt);
  EXPECT_EQ(back.vehicle.yaw_slip, p.vehicle.yaw_slip);
  EXPECT_EQ(back.lidar.columns, 2048);
  EXPECT_EQ(back.lidar.frame_id, "os_lidar");
  EXPECT_FALSE(back.follow_terrain);

  WorldDescription w;
  w.cylinders.push_back({"post", 3.0, -1.0, 0.2, 1.5});
  const WorldDescription wb = worldDescriptionFromYaml(toYaml(w));
  ASSERT_EQ(wb.cylinders.size(), 1u);
  EXPECT_EQ(wb.cylinders[0].name, "post");
  EXPECT_EQ(wb.cylinders[0].radius, 0.2);
  EXPECT_EQ(emitted(toYaml(wb)), emitted(toYaml(w)));
}

TEST(SimYaml, LocalisationProfileGivesTheBaseValuesAndFieldsOverrideIt) {
  // The figures are the ones docs/metrics.md states for the paper's RTK conditions.
  const SimulatorParameters rtk =
      simulatorParametersFromYaml(YAML::Load("{localisation_profile: rtk}"));
  EXPECT_EQ(rtk.localisation_profile, LocalisationProfile::kRtk);
  EXPECT_DOUBLE_EQ(rtk.localisation.position_stddev, 0.002);
  EXPECT_DOUBLE_EQ(rtk.localisation.position_bias_stddev, 0.005);
  EXPECT_DOUBLE_EQ(rtk.localisation.position_bias_correlation_time, 60.0);
  EXPECT_DOUBLE_EQ(rtk.localisation.yaw_stddev, 0.002);
  // A field given beside the profile wins, whatever its place in the file.
  const SimulatorParameters mixed = simulatorParametersFromYaml(
      YAML::Load("{localisation: {yaw_stddev: 0.01}, localisation_profile: rtk}"));
  EXPECT_DOUBLE_EQ(mixed.localisation.yaw_stddev, 0.01);
  EXPECT_DOUBLE_EQ(mixed.localisation.position_stddev, 0.002);
  // Without a profile the GNSS-like defaults stay.
  const SimulatorParameters gnss = simulatorParametersFromYaml(YAML::Load("{}"));
  EXPECT_EQ(gnss.localisation_profile, LocalisationProfile::kGnss);
  EXPECT_DOUBLE_EQ(gnss.localisation.position_stddev, 0.01);
  // Written out and read back, the profile and its values survive.
  const SimulatorParameters back = simulatorParametersFromYaml(toYaml(mixed));
  EXPECT_EQ(back.localisation_profile, LocalisationProfile::kRtk);
  EXPECT_DOUBLE_EQ(back.localisation.yaw_stddev, 0.01);
  EXPECT_DOUBLE_EQ(back.localisation.position_bias_stddev, 0.005);

  const std::string e =
      errorOf([] { simulatorParametersFromYaml(YAML::Load("{localisation_profile: ppp}")); });
  EXPECT_TRUE(contains(e, "sim.localisation_profile")) << e;
  EXPECT_TRUE(contains(e, "'ppp'")) << e;
  EXPECT_THROW(localisationProfileFromString("ppp"), std::invalid_argument);
}

TEST(SimYaml, UnreadableFileNamesTheFile) {
  const std::string e = errorOf([] { loadYamlFile("/nonexistent/sim.yaml"); });
  EXPECT_TRUE(contains(e, "/nonexistent/sim.yaml")) << e;
}

}  // namespace
}  // namespace orchard_nav::sim
