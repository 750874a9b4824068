// The sim node (docs/design.md sections 2 and 7): a thin shell around sim::Simulator that owns the
// simulation clock. It holds no algorithm: the world, vehicle, LiDAR, localisation and
// collision models are the sim core's.
//
// Time. The node is the /clock source, so it always runs on the system clock itself
// (use_sim_time:=true is rejected). Sim time starts at 0 and advances by physics_dt per
// Simulator step; a wall timer paces the steps so that sim time runs real_time_factor times
// faster than wall time. When the steps (mostly the LiDAR ray casting, tens of ms per scan)
// cannot keep up, or the process stalls, the node simply runs slower than asked and logs it
// (throttled): it never catches up in a burst (at most one step more than a normal tick,
// sim::RealTimePacer) and never skips physics or scans. Every stamp is sim time.
//
// Topics (relative names are resolved in the node's namespace):
// clang-format off
//   /clock              rosgraph_msgs/Clock           pub, best effort keep last 1, clock_rate_hz
//   odom                nav_msgs/Odometry             pub, reliable keep last 10, odom_rate_hz:
//                       frame odom, child base_link, the noisy (GNSS-RTK/IMU-like) pose and
//                       body twist with their σ² on the covariance diagonals
//   /tf                 tf2_msgs/TFMessage            pub, reliable keep last 100: odom →
//                       base_link from the same noisy pose, with each odom message
//   ouster/points       sensor_msgs/PointCloud2       pub, best effort keep last 5, at the
//                       LiDAR rate (10 Hz of sim time): organised 64 × lidar_columns cloud,
//                       frame os_sensor, fields x, y, z, intensity (float32), ring (uint16)
//   sim/ground_truth    nav_msgs/Odometry             pub, reliable keep last 10, odom_rate_hz:
//                       the TRUE base pose (3D, with terrain height and tilt) and body twist,
//                       zero covariance, for the evaluation
//   sim/collision       geometry_msgs/PoseStamped     pub, reliable transient local depth 1:
//                       the true pose at the first contact of the footprint with a trunk or
//                       an obstacle, stamped with the contact time (published once; there is
//                       no Bool type on the wire, so "a sample exists" means "collided")
//   cmd_vel             geometry_msgs/Twist           sub, reliable keep last 10: linear.x and
//                       angular.z are held until the next command; a command with any
//                       non-finite component is rejected (counted, throttled warning)
// clang-format on
// Watchdog: when no valid cmd_vel arrived for cmd_timeout seconds of sim time, the commanded
// speed is zero, as a chassis controller's watchdog does.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "orchard_nav/parameters/schema.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav::components {

/// The node's parameters (params/sim.yaml documents each with its default).
struct SimNodeSettings {
  std::string world_file;             ///< scenario/world YAML; empty = the core's default world
  std::int64_t seed = 1;              ///< noise streams (localisation, LiDAR, slip), ≥ 0
  std::int64_t world_seed = 1;        ///< tree jitter, missing plants, ground waves, ≥ 0
  double real_time_factor = 1.0;      ///< sim seconds per wall second, [0.01, 100]
  double physics_dt = 0.01;           ///< [s] sim time per Simulator step, [0.001, 0.1]
  std::int64_t lidar_columns = 1024;  ///< 1024 or 2048 (Ouster OS1 modes)
  bool lidar_enabled = true;          ///< false: no /ouster/points (much faster runs)
  double odom_rate_hz = 50.0;         ///< /odom, /tf and ground-truth rate [Hz], [1, 1000]
  double clock_rate_hz = 100.0;       ///< /clock rate in sim time [Hz], [1, 1000]
  std::vector<double> initial_pose{0.0, 0.0, 0.0};  ///< x [m], y [m], yaw [rad] in odom
  double cmd_timeout = 0.5;  ///< [s] of sim time without cmd_vel → zero command, [0.001, 60]
};

/// The rows of SimNodeSettings, in declaration order (cmd_timeout is dynamic: the watchdog reads
/// it every physics step).
const parameters::Schema<SimNodeSettings>& simSettingsSchema();

/// The schema's rows and the cross-field rules (lidar_columns is 1024 or 2048).
/// @throws parameters::ParameterValueError naming the first parameter that breaks one.
void validateSimSettings(const SimNodeSettings& settings);

class SimComponent {
 public:
  /// Declares and checks every parameter, loads the world, builds the Simulator, then creates
  /// the endpoints and the pacing timer.
  /// @throws ros::ParameterError naming the parameter (or the world file and key) for a bad
  /// value, an unknown key or use_sim_time:=true.
  SimComponent(ros::Context& context, ros::NodeOptions options);
  ~SimComponent();
  SimComponent(const SimComponent&) = delete;
  SimComponent& operator=(const SimComponent&) = delete;

  /// Logs a summary (sim time reached, collisions, rejected commands); the sim has nothing to
  /// bring to a safe state.
  void onShutdown();

  ros::Node& node();
  const SimNodeSettings& settings() const;
  /// Sim time reached [s].
  double simTime() const;
  /// cmd_vel messages rejected as non-finite so far.
  std::uint64_t rejectedCommands() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace orchard_nav::components
