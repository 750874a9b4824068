// The sim node's parameters (SimNodeSettings) in schema form: one row per parameter drives the
// declarations, the descriptors describe_parameters serves, live tuning of cmd_timeout and the
// generated table of docs/parameters.md. The world, vehicle, LiDAR and localisation models come
// from world_file (the sim core's own YAML, src/sim/sim_yaml.cpp), not from ROS parameters.
#include "orchard_nav/components/sim_component.hpp"

namespace orchard_nav::components {

const parameters::Schema<SimNodeSettings>& simSettingsSchema() {
  using namespace orchard_nav::parameters;
  using S = SimNodeSettings;
  constexpr auto kRo = Mutability::kReadOnly;
  constexpr auto kDyn = Mutability::kDynamic;
  static const Schema<S> kSchema{
      "sim",
      {
          field<&S::world_file>("world_file", "", finite(), kRo,
                                "scenario/world YAML with 'world:' and/or 'sim:' sections; empty "
                                "= the sim core's default orchard"),
          field<&S::seed>("seed", "", atLeast(0), kRo,
                          "seed of the noise streams: localisation, LiDAR range noise, slip"),
          field<&S::world_seed>("world_seed", "", atLeast(0), kRo,
                                "seed of the world: tree jitter, missing plants, ground waves"),
          field<&S::real_time_factor>("real_time_factor", "", closed(0.01, 100), kRo,
                                      "sim seconds per wall second (sizes the pacing timer)"),
          field<&S::physics_dt>("physics_dt", "s", closed(0.001, 0.1), kRo,
                                "sim time advanced per physics step"),
          field<&S::lidar_columns>("lidar_columns", "", closed(1024, 2048), kRo,
                                   "LiDAR azimuth samples per turn (64 beams, 10 Hz): 1024 or "
                                   "2048"),
          field<&S::lidar_enabled>("lidar_enabled", "", finite(), kRo,
                                   "publish ouster/points; false: no ray casting (faster runs)"),
          field<&S::odom_rate_hz>("odom_rate_hz", "Hz", closed(1, 1000), kRo,
                                  "odom, /tf and sim/ground_truth rate in sim time, at most one "
                                  "per physics step"),
          field<&S::clock_rate_hz>("clock_rate_hz", "Hz", closed(1, 1000), kRo,
                                   "/clock rate in sim time, at most one per physics step"),
          array<&S::initial_pose>("initial_pose", "m, m, rad", finite(), 3, kRo,
                                  "initial base_link [x, y, yaw] in odom (= world)"),
          field<&S::cmd_timeout>("cmd_timeout", "s", closed(0.001, 60), kDyn,
                                 "sim seconds without a valid cmd_vel before the command is "
                                 "zeroed (chassis watchdog)"),
      }};
  return kSchema;
}

void validateSimSettings(const SimNodeSettings& settings) {
  const auto& schema = simSettingsSchema();
  schema.validate(settings);
  schema.require(settings.lidar_columns == 1024 || settings.lidar_columns == 2048, "lidar_columns",
                 "1024 or 2048 (the Ouster OS1 modes)",
                 static_cast<double>(settings.lidar_columns));
}

}  // namespace orchard_nav::components
