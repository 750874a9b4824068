// A tracked (skid-steer) vehicle: a unicycle whose track speeds follow the command through a
// first-order lag with acceleration limits, and whose motion over the ground loses a share of
// the track speed to slip.
//
// Per step of length dt, with the command clamped to the speed limits (v_c, ω_c):
//   v⁺ = v + clamp((v_c − v)·(1 − e^(−dt/τ_v)), ±a_max·dt)      (τ_v = 0: no lag)
//   ω⁺ = ω + clamp((ω_c − ω)·(1 − e^(−dt/τ_ω)), ±α_max·dt)
// The ground-frame body twist is
//   v_x = (1 − s_v)·v⁺,   ω_z = (1 − s_ω)·ω⁺,   v_y = −k_lat·v_x·ω_z (skid outwards in turns)
// with s_v = longitudinal_slip + n_v, s_ω = yaw_slip + n_ω, where n_v, n_ω are
// Ornstein–Uhlenbeck processes of stationary σ = slip_noise_stddev and correlation time
// slip_noise_correlation_time (slip changes with the soil, not from one 10 ms step to the
// next), and s is kept in [0, 0.95]. The pose integrates this constant body twist over dt
// exactly (an arc of radius v_x/ω_z, or a straight segment).
#pragma once

#include <cstdint>
#include <random>

#include "orchard_nav/geometry/pose2d.hpp"

namespace orchard_nav::sim {

struct TrackedVehicleParameters {
  double linear_time_constant = 0.15;     ///< τ_v of the speed lag [s], [0, 10]; 0 = no lag
  double angular_time_constant = 0.10;    ///< τ_ω of the yaw-rate lag [s], [0, 10]; 0 = no lag
  double max_linear_acceleration = 1.0;   ///< a_max [m/s²], > 0
  double max_angular_acceleration = 2.0;  ///< α_max [rad/s²], > 0
  double max_linear_speed = 1.0;          ///< forward limit [m/s], > 0
  double max_reverse_speed = 0.5;         ///< backward limit (a magnitude) [m/s], ≥ 0
  double max_angular_speed = 1.5;         ///< |ω| limit [rad/s], > 0
  double longitudinal_slip = 0.03;        ///< mean s_v: share of track speed lost [-], [0, 0.95]
  double yaw_slip = 0.05;                 ///< mean s_ω: share of yaw rate lost [-], [0, 0.95]
  double slip_noise_stddev = 0.0;         ///< σ of the slip noise [-], [0, 0.5]; 0 = deterministic
  double slip_noise_correlation_time = 1.0;  ///< of the slip noise [s], > 0
  double lateral_slip_gain = 0.0;            ///< k_lat [s], [0, 1]; 0 = no sideways skid
  double length = 1.2;  ///< footprint length L along x [m], > 0 (Smooth-Planner does not give it)
  double width = 0.8;   ///< footprint width W along y [m], > 0
  double footprint_offset_x = 0.0;  ///< footprint centre ahead of base_link [m], finite

  /// Throws std::invalid_argument naming the first invalid field.
  void validate() const;
};

/// A velocity command, as geometry_msgs/Twist linear.x and angular.z.
struct VelocityCommand {
  double linear = 0.0;   ///< [m/s]
  double angular = 0.0;  ///< [rad/s]
};

/// Body-frame twist over the ground (what odometry reports).
struct BodyTwist {
  double vx = 0.0;  ///< forward [m/s]
  double vy = 0.0;  ///< left [m/s]
  double wz = 0.0;  ///< yaw rate [rad/s]
};

class TrackedVehicle {
 public:
  /// Throws std::invalid_argument if the parameters do not validate or the pose is not finite.
  TrackedVehicle(const TrackedVehicleParameters& parameters, const Pose2D& initial_pose,
                 std::uint64_t seed);

  /// Advances by dt with the command held constant (see the file comment for the equations).
  /// A non-finite command component is treated as 0 (a bad message never moves the robot).
  /// @pre dt > 0 and finite (throws std::invalid_argument otherwise).
  void step(const VelocityCommand& command, double dt);

  /// Puts the vehicle at rest at a pose.
  void reset(const Pose2D& pose);

  const Pose2D& pose() const { return pose_; }
  /// Lagged track speed v and yaw rate ω (before slip).
  double trackSpeed() const { return v_; }
  double trackYawRate() const { return w_; }
  /// Ground-frame body twist after slip, held over the last step.
  const BodyTwist& twist() const { return twist_; }
  const TrackedVehicleParameters& parameters() const { return parameters_; }

 private:
  TrackedVehicleParameters parameters_;
  Pose2D pose_;
  double v_ = 0.0;
  double w_ = 0.0;
  double slip_noise_v_ = 0.0;
  double slip_noise_w_ = 0.0;
  BodyTwist twist_;
  std::mt19937_64 rng_;
};

}  // namespace orchard_nav::sim
