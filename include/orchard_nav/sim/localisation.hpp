// GNSS-RTK + IMU-like localisation: the true planar pose and twist with noise.
//
// Position error = b + w: b is a first-order Gauss–Markov bias (stationary σ_b, correlation
// time τ_b; RTK errors drift slowly with multipath) and w white N(0, σ_p²) per axis. Yaw error
// is white N(0, σ_ψ²) (the IMU heading as in the curvature-constrained controller paper, no fusion
// filter). The twist gets white noise of its own. Every draw comes from the component's own
// std::mt19937_64.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "orchard_nav/geometry/pose2d.hpp"
#include "orchard_nav/sim/tracked_vehicle.hpp"

namespace orchard_nav::sim {

struct LocalisationParameters {
  double position_stddev = 0.01;      ///< σ_p, white, per axis [m], [0, 10]; RTK fix ≈ 0.01
  double position_bias_stddev = 0.0;  ///< σ_b, slow drift, per axis [m], [0, 10]; 0 = none
  double position_bias_correlation_time = 30.0;  ///< τ_b [s], > 0
  double yaw_stddev = 0.005;                     ///< σ_ψ [rad], [0, 1]; 0.005 rad ≈ 0.3°
  double linear_velocity_stddev = 0.01;          ///< on vx and vy [m/s], [0, 10]
  double angular_velocity_stddev = 0.005;        ///< on wz [rad/s], [0, 10]

  /// Throws std::invalid_argument naming the first invalid field.
  void validate() const;
};

/// Named noise profiles, the base values of LocalisationParameters (YAML: gnss, rtk):
/// - "gnss": the struct defaults, a GNSS-like fix (σ_p = 1 cm white per axis, σ_ψ = 5 mrad,
///   σ_v = 1 cm/s, σ_ω = 5 mrad/s, no bias).
/// - "rtk": the field conditions of "Curvature-Constrained Motion Planning Method for
///   Differential-Drive Mobile Robot Platforms" (RTK fix, "< 3 cm total", waypoint errors of
///   2–6 mm on its straight runs, IMU yaw): σ_p = 2 mm white (the fix's short-term scatter, which
///   bounds those mm errors), a Gauss–Markov bias of σ_b = 5 mm per axis with τ_b = 60 s (the
///   slow multipath drift; per axis √(2² + 5²) = 5.4 mm, so 3σ = 1.6 cm < 3 cm), σ_ψ = 2 mrad
///   (0.1°), σ_v = 5 mm/s, σ_ω = 2 mrad/s.
enum class LocalisationProfile { kGnss, kRtk };

LocalisationParameters localisationProfile(LocalisationProfile profile);

/// "gnss" / "rtk".
std::string toString(LocalisationProfile profile);
/// @throws std::invalid_argument for a name other than gnss or rtk.
LocalisationProfile localisationProfileFromString(const std::string& name);

/// One localisation output, what /odom carries.
struct LocalisationMeasurement {
  double stamp = 0.0;  ///< simulation time of the sample [s]
  Pose2D pose;         ///< noisy pose in odom
  BodyTwist twist;     ///< noisy body twist
};

class Localisation {
 public:
  /// Throws std::invalid_argument if the parameters do not validate.
  Localisation(const LocalisationParameters& parameters, std::uint64_t seed);

  /// A measurement of (true_pose, true_twist) at time `stamp`; dt_since_last ≥ 0 [s] advances
  /// the bias process (0 for the first sample). Draw order: bias x, y; white x, y, yaw; twist
  /// vx, vy, wz (a draw is skipped when its σ is 0, so σ = 0 returns the truth).
  LocalisationMeasurement measure(const Pose2D& true_pose, const BodyTwist& true_twist,
                                  double stamp, double dt_since_last);

  const LocalisationParameters& parameters() const { return parameters_; }

 private:
  double gaussian(double stddev);

  LocalisationParameters parameters_;
  std::mt19937_64 rng_;
  double bias_x_ = 0.0;
  double bias_y_ = 0.0;
  bool bias_initialised_ = false;
};

}  // namespace orchard_nav::sim
