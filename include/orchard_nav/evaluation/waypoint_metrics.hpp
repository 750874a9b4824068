// Waypoint-following metrics of one run ("Curvature-Constrained Motion Planning Method for
// Differential-Drive Mobile Robot Platforms", Section 3 and Table 2; "the paper" below).
#pragma once

#include <cstddef>
#include <vector>

#include "orchard_nav/evaluation/trajectory.hpp"

namespace orchard_nav::evaluation {

/// How the closest approach e_i of waypoint W_i to the executed trajectory is measured.
enum class ClosestApproach {
  /// e_i = min_k ‖p_k − W_i‖₂ over the recorded samples p_k: the paper's formula (Section 3),
  /// which on 0.2 s samples at 0.6 m/s (0.12 m apart) has a floor of up to 6 cm.
  kSamples,
  /// e_i = min_k dist(W_i, [p_k, p_{k+1}]), the distance to the continuous trajectory (the
  /// samples joined by straight segments; at 50 Hz and 0.6 m/s a chord of 12 mm on an 8 m
  /// radius deviates from the arc by 2 µm).
  kSegments,
};

/// Parameters of computeWaypointMetrics().
struct WaypointMetricsParameters {
  /// Closest approach to the samples (the paper's formula) or to the segments between them.
  ClosestApproach closest_approach = ClosestApproach::kSamples;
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
  /// Closest-approach distance e_i of each waypoint W_i [m], measured as
  /// WaypointMetricsParameters::closest_approach says.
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
  /// Where kappa_max_geometric occurs: time since the first sample [s] and position (NaN when
  /// kappa_max_geometric is NaN), to tell start-up, waypoint switching and the final stop apart.
  double kappa_peak_time = 0.0;
  Point2 kappa_peak_position;
};

/// Distance from `point` to the segment [a, b] (to a when a = b) [m].
double pointToSegmentDistance(const Point2& point, const Point2& a, const Point2& b);

/// @throws std::invalid_argument for an invalid trajectory, no waypoints, a non-finite waypoint
/// or invalid parameters.
WaypointMetrics computeWaypointMetrics(const Trajectory& trajectory,
                                       const std::vector<Point2>& waypoints,
                                       const WaypointMetricsParameters& parameters = {});

/// One run evaluated three ways.
struct WaypointTrialEvaluation {
  /// The headline: closest approach to the continuous full-rate trajectory (kSegments).
  WaypointMetrics continuous;
  /// The paper's formula on the 0.2 s resampling (the paper's logging): closest approach to the
  /// samples (kSamples); its kappa_max_geometric is the one compared with the paper.
  WaypointMetrics logged;
  /// The paper's formula on every recorded sample (kSamples).
  WaypointMetrics full_rate;
};

/// `parameters.closest_approach` is ignored: each member of the result sets its own.
WaypointTrialEvaluation evaluateWaypointTrial(const Trajectory& full_rate,
                                              const std::vector<Point2>& waypoints,
                                              const WaypointMetricsParameters& parameters = {},
                                              double log_period = kPaperLogPeriod);

}  // namespace orchard_nav::evaluation
