// Obstacle-avoidance metrics of one trial ("Smooth-Planner: a robust gradient-based local
// trajectory planning method for non-holonomic orchard robots", Table 1 and Figs. 6-8; "the paper"
// below).
#pragma once

#include <string>

#include "orchard_nav/evaluation/avoidance_span.hpp"
#include "orchard_nav/evaluation/clearance.hpp"
#include "orchard_nav/evaluation/polyline.hpp"
#include "orchard_nav/evaluation/trajectory.hpp"

namespace orchard_nav::evaluation {

/// Parameters of computeAvoidanceMetrics().
struct AvoidanceParameters {
  /// Distance from the path centreline to the row boundary [m]; the paper uses half the 4.5 m
  /// row spacing, 2.25 m. Range (0, inf).
  double row_half_width = 2.25;
  /// |e| above which the robot is "avoiding" [m], default 0.05 m (above the paper's < 3 cm
  /// straight-line tracking error, below any deliberate manoeuvre). Range (0, inf).
  double deviation_threshold = 0.05;
  /// Excursions above the threshold separated by at most this gap [s] belong to one
  /// manoeuvre (so the overshoot on the other side of the path after clearing the obstacle
  /// counts as part of it). Default 1.0 s. Range [0, inf).
  double merge_gap = 1.0;

  /// @throws std::invalid_argument naming the field and the expected range.
  void validate() const;
};

/// The task path, what is in the row, and the robot's footprint.
struct AvoidanceScene {
  Polyline task_path;
  Obstacles obstacles;
  Footprint footprint;
};

/// Metrics of one trial. Notation: e_k is the signed lateral deviation of sample k
/// (pathErrors()), a_k = |e_k|.
struct AvoidanceMetrics {
  std::size_t samples = 0;
  /// max_k a_k [m] ("Max. Lateral Deviation", paper Table 1), its time and its signed value.
  double max_abs_lateral_deviation = 0.0;
  double time_of_max_lateral_deviation = 0.0;
  double signed_lateral_deviation_at_max = 0.0;
  /// sqrt(mean_k e_k²) over all samples [m].
  double rms_lateral_deviation = 0.0;
  /// The paper's "Min. Safety Margin": row_half_width − max_k a_k [m] (distance of the path's
  /// farthest point from the row boundary; it ignores the robot's width).
  double paper_safety_margin = 0.0;
  /// True clearance: min over samples and obstacles/trunks of the distance between the
  /// footprint rectangle at the sample pose and the obstacle [m] (+inf with no obstacles).
  double min_footprint_clearance = 0.0;
  double time_of_min_clearance = 0.0;
  std::string nearest_obstacle;
  bool collision = false;
  /// Whether an avoidance manoeuvre was found (max a_k > deviation_threshold). When false the
  /// avoidance_* fields are NaN.
  bool avoidance_detected = false;
  /// Start / end of the manoeuvre [s]: the threshold crossings (a linearly interpolated between
  /// samples) of the excursion above the threshold that contains the maximum, extended over
  /// neighbouring excursions within merge_gap. A run starting at the first sample starts at t_0;
  /// one still above at the last sample ends at t_N.
  double avoidance_start_time = 0.0;
  double avoidance_end_time = 0.0;
  /// end − start [s] ("Avoidance Duration", paper Table 1).
  double avoidance_duration = 0.0;
  /// Positions and path stations [m] at the start and end (paper Fig. 6: x = 4.35 → 8.32 m).
  Point2 avoidance_start_position;
  Point2 avoidance_end_position;
  double avoidance_start_station = 0.0;
  double avoidance_end_station = 0.0;
  /// Arc length of the executed trajectory from start to end [m] ("Total Path Length", paper
  /// Table 1: the length of the manoeuvre, 4.12 m for a ~4 m long bypass).
  double avoidance_path_length = 0.0;
  /// The stations of the manoeuvre and the paper's span, initiation -> obstacle cleared
  /// (avoidance_span.hpp); the avoidance_* fields above are the full excursion.
  AvoidanceSpan span;
  /// Arc length of the whole recorded trajectory [m].
  double total_path_length = 0.0;
  /// Return to the path after the manoeuvre: max a_k over the samples from t_end + merge_gap on
  /// (once a further excursion could no longer have merged into the manoeuvre; 0 when there are
  /// none) [m], and a at the last sample [m].
  double post_avoidance_max_abs_lateral_deviation = 0.0;
  double final_abs_lateral_deviation = 0.0;
  /// max_k |wrapAngle(θ_k − ψ_k)| [rad], ψ_k the nearest path segment's direction, and its
  /// time (paper Fig. 7: 1.07 rad at t = 9.4 s).
  double max_abs_heading_deviation = 0.0;
  double time_of_max_heading_deviation = 0.0;
};

/// Computes the metrics over the given samples (whatever their rate).
/// @throws std::invalid_argument for an invalid trajectory (< 2 samples, non-finite values,
/// non-increasing time), scene or parameters.
AvoidanceMetrics computeAvoidanceMetrics(const Trajectory& trajectory, const AvoidanceScene& scene,
                                         const AvoidanceParameters& parameters = {});

/// The metrics of one trial twice: on the 0.2 s resampling the paper's tables come from, and
/// on every recorded sample (the clearance in particular is only trustworthy at full rate).
struct AvoidanceTrialEvaluation {
  AvoidanceMetrics logged;
  AvoidanceMetrics full_rate;
};

AvoidanceTrialEvaluation evaluateAvoidanceTrial(const Trajectory& full_rate,
                                                const AvoidanceScene& scene,
                                                const AvoidanceParameters& parameters = {},
                                                double log_period = kPaperLogPeriod);

}  // namespace orchard_nav::evaluation
