// Per-sample errors of a trajectory against the task path (the series that are plotted and
// written to CSV).
#pragma once

#include <vector>

#include "orchard_nav/evaluation/polyline.hpp"
#include "orchard_nav/evaluation/trajectory.hpp"

namespace orchard_nav::evaluation {

/// Errors of one sample against the path.
struct PathErrorSample {
  double t = 0.0;
  /// Signed lateral deviation e [m], PathProjection::lateral (left positive).
  double lateral = 0.0;
  /// Heading deviation [rad]: wrapAngle(θ − ψ) with ψ the direction of the nearest segment.
  double heading_deviation = 0.0;
  /// Direction ψ of the nearest path segment [rad].
  double path_heading = 0.0;
  /// Station along the path [m].
  double station = 0.0;
};

/// Projects every sample onto `path`.
std::vector<PathErrorSample> pathErrors(const Trajectory& trajectory, const Polyline& path);

/// Curvature from the twist, κ_k = ω_k / v_k, when |v_k| >= min_speed; NaN below it (at low
/// speed ω/v is noise over nearly nothing: a robot creeping at 1 cm/s turning at 0.1 rad/s
/// would report 10 rad/m). @pre min_speed > 0.
double twistCurvature(const TrajectorySample& sample, double min_speed);

/// Menger curvature of three positions, κ = 4·Area / (|ab|·|bc|·|ca|) = 2·cross(b−a, c−b) /
/// (|ab|·|bc|·|ca|), signed (left turn positive); NaN when |ab| or |bc| < min_chord (the
/// chord guard: positions a few millimetres apart carry only localisation noise).
double mengerCurvature(const Point2& a, const Point2& b, const Point2& c, double min_chord);

/// Geometric curvature at every sample k: mengerCurvature(p_i, p_k, p_j) with i the latest
/// earlier and j the earliest later sample at least min_chord away from p_k (so the result does
/// not depend on the sampling rate: at 0.6 m/s and 0.2 s consecutive samples are 0.12 m apart
/// and i = k-1, j = k+1; at 100 Hz the neighbours are skipped until the chord is long enough).
/// NaN where no such i or j exists (ends, standing still).
std::vector<double> geometricCurvature(const Trajectory& trajectory, double min_chord);

}  // namespace orchard_nav::evaluation
