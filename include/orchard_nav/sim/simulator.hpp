// The simulated robot in its orchard: world, tracked vehicle, localisation and LiDAR, advanced
// together in fixed physics steps. Deterministic: the same world, parameters, seed and
// sequence of step() calls give bit-identical poses, measurements and scans.
//
// Time starts at 0. Localisation samples are taken at multiples of 1/localisation_rate and
// scans at multiples of 1/lidar.rate (both at t = 0 too), each at the first physics step that
// reaches the due time. With lidar.motion_distortion a scan is the sweep between two due
// times instead: stamped at the first, available at the second (none at t = 0). base_link sits on
// the ground under the vehicle centre; with follow_terrain its z is the ground height and its z
// axis the ground normal (roll and pitch from the height field), which tilts the LiDAR as on real
// uneven ground.
//
// Frames: the world frame is `odom` (GNSS-RTK gives a pose in a fixed frame), so truePose()
// and measuredPose() are odom → base_link; scans are in the LiDAR frame (lidar.frame_id).
// The vehicle body does not occlude the LiDAR (true for a body lower than the sensor's
// −22.5° beams, about 0.75 m with the default mount). Not thread-safe: one caller at a time.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>

#include "orchard_nav/sim/collision.hpp"
#include "orchard_nav/sim/lidar.hpp"
#include "orchard_nav/sim/localisation.hpp"
#include "orchard_nav/sim/tracked_vehicle.hpp"
#include "orchard_nav/sim/world.hpp"

namespace orchard_nav::sim {

struct SimulatorParameters {
  double physics_dt = 0.01;         ///< longest vehicle integration step [s], (0, 0.1]
  double localisation_rate = 50.0;  ///< pose/odometry samples per second [Hz], (0, 1000]
  bool lidar_enabled = true;        ///< false: no scans are computed (faster runs)
  bool follow_terrain = true;       ///< tilt and lift base_link with the ground (see above)
  double initial_x = 0.0;           ///< initial base_link x [m], finite
  double initial_y = 0.0;           ///< initial base_link y [m], finite
  double initial_yaw = 0.0;         ///< initial heading [rad], finite
  TrackedVehicleParameters vehicle;
  LidarParameters lidar;
  /// The localisation noise profile (localisationProfile(); YAML gnss or rtk). The YAML loader
  /// starts `localisation` from it and the fields given there override it; in C++ assign
  /// localisation = localisationProfile(profile) as well.
  LocalisationProfile localisation_profile = LocalisationProfile::kGnss;
  LocalisationParameters localisation;

  /// Throws std::invalid_argument naming the first invalid field (nested ones as
  /// "vehicle.max_linear_speed" etc.).
  void validate() const;
};

/// The first time the footprint touched an object.
struct CollisionEvent {
  double time = 0.0;  ///< [s]
  ObjectRef object;
};

class Simulator {
 public:
  /// Takes ownership of the world. Every random stream derives from `seed` (see random.hpp).
  /// Takes the t = 0 localisation sample and scan. Throws std::invalid_argument if the
  /// parameters do not validate.
  Simulator(World world, const SimulatorParameters& parameters, std::uint64_t seed);

  /// Advances the simulation by dt [s] with the command held: ⌈dt/physics_dt⌉ equal vehicle
  /// steps, sampling localisation and LiDAR when due and tracking collisions and clearance
  /// after each. If several scans fall due within one call only the latest is kept.
  /// @pre dt > 0 and finite (throws std::invalid_argument otherwise); dt ≤ 3600.
  void step(const VelocityCommand& command, double dt);

  /// Simulation time [s].
  double time() const { return time_; }

  const Pose2D& truePose() const { return vehicle_.pose(); }
  const BodyTwist& trueTwist() const { return vehicle_.twist(); }
  /// world_T_base_link in 3D (with terrain height and tilt when follow_terrain).
  Eigen::Isometry3d trueBasePose3d() const;
  /// world_T_sensor = world_T_base_link · mounting pose.
  Eigen::Isometry3d trueSensorPose() const;

  /// The latest localisation sample.
  const LocalisationMeasurement& measuredPose() const { return measurement_; }
  /// The latest sample if it has not been taken yet (each sample is returned once).
  std::optional<LocalisationMeasurement> takeMeasurement();

  /// The latest scan if it has not been taken yet (each scan is returned once); nothing
  /// when the LiDAR is disabled.
  std::optional<LidarScan> scan();
  /// Scans computed but replaced before being taken (the caller stepped too far at once).
  std::uint64_t droppedScans() const { return dropped_scans_; }

  /// Objects the footprint touches now.
  CollisionReport collision() const;
  /// Signed clearance of the footprint now.
  Clearance clearance() const;
  /// The first collision since construction, if any (checked after every physics step).
  const std::optional<CollisionEvent>& firstCollision() const { return first_collision_; }
  /// Smallest clearance seen after any physics step since construction (and at t = 0).
  const Clearance& minimumClearanceSoFar() const { return min_clearance_; }

  const World& world() const { return world_; }
  const TrackedVehicle& vehicle() const { return vehicle_; }
  const Lidar& lidar() const { return lidar_; }
  const SimulatorParameters& parameters() const { return parameters_; }

 private:
  void sampleLocalisation();
  void sampleLidar();
  void trackSafety();

  SimulatorParameters parameters_;
  World world_;
  TrackedVehicle vehicle_;
  Localisation localisation_;
  Lidar lidar_;
  std::mt19937_64 lidar_rng_;

  double time_ = 0.0;
  std::uint64_t localisation_samples_ = 0;  // samples taken, next due at this / rate
  std::uint64_t lidar_samples_ = 0;
  LocalisationMeasurement measurement_;
  bool measurement_taken_ = false;
  struct SweepStart {
    Eigen::Isometry3d pose;
    double time = 0.0;
  };
  std::optional<SweepStart> sweep_start_;  // with lidar.motion_distortion
  std::optional<LidarScan> pending_scan_;
  std::uint64_t dropped_scans_ = 0;
  std::optional<CollisionEvent> first_collision_;
  Clearance min_clearance_;
};

}  // namespace orchard_nav::sim
