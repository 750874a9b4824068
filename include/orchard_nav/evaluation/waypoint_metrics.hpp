// Waypoint-following metrics of one run ("Curvature-Constrained Motion Planning Method for
// Differential-Drive Mobile Robot Platforms", Section 3 and Table 2; "the paper" below).
#pragma once

#include <cstddef>
#include <vector>

#include "orchard_nav/evaluation/trajectory.hpp"

namespace orchard_nav::evaluation {

/// Parameters of computeWaypointMetrics().
struct WaypointMetricsParameters {
  /// Low-speed guard of the twist curvature κ = ω/v [m/s]: samples with |v| below it are left
  /// out. Default 0.05 m/s (a third of the paper's v_min 0.15 m/s). Range (0, inf).
  double curvature_min_speed = 0.05;
  /// Chord guard of the geometric (Menger) curvature [m]: triplets with a chord shorter than
  /// this are left out. Default 0.02 m (at 0.6 m/s and 0.2 s the chord is 0.12 m). Range (0, inf).
  double curvature_min_chord = 0.02;

  /// @throws std::invalid_argument naming the field and the expected range.
  void validate() const;
};

/// Metrics of one run.
struct WaypointMetrics {
  /// e_i = min_k ‖p_k − W_i‖₂ for each waypoint W_i over the trajectory samples p_k [m] (the
  /// paper's closest-approach distance, Eq. in Section 3, to the SAMPLES, not to the segments).
  std::vector<double> errors;
  /// MAE = (1/n) Σ e_i, RMSE = sqrt((1/n) Σ e_i²), max = max_i e_i [m], and argmax i.
  double mae = 0.0;
  double rmse = 0.0;
  double max = 0.0;
  std::size_t worst_waypoint = 0;
  /// max_k |ω_k / v_k| over samples with |v_k| >= curvature_min_speed [rad/m] (what the
  /// controller commanded / the odometry measured); NaN when no sample qualifies.
  double kappa_max_twist = 0.0;
  /// max_k |Menger curvature of (p_{k−1}, p_k, p_{k+1})| with the chord guard [rad/m] (what the
  /// executed path's geometry shows; the paper's κmax comes from the recorded poses, so this is
  /// the one to compare, computed on the 0.2 s samples); NaN when no triplet qualifies.
  double kappa_max_geometric = 0.0;
};

/// @throws std::invalid_argument for an invalid trajectory, no waypoints, a non-finite waypoint
/// or invalid parameters.
WaypointMetrics computeWaypointMetrics(const Trajectory& trajectory,
                                       const std::vector<Point2>& waypoints,
                                       const WaypointMetricsParameters& parameters = {});

/// The metrics on the 0.2 s resampling (the paper's logging) and on every recorded sample.
struct WaypointTrialEvaluation {
  WaypointMetrics logged;
  WaypointMetrics full_rate;
};

WaypointTrialEvaluation evaluateWaypointTrial(const Trajectory& full_rate,
                                              const std::vector<Point2>& waypoints,
                                              const WaypointMetricsParameters& parameters = {},
                                              double log_period = kPaperLogPeriod);

}  // namespace orchard_nav::evaluation
