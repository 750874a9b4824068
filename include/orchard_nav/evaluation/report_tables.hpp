// Report output a person opens: per-trial CSV and markdown tables beside the papers' values:
// "Smooth-Planner: a robust gradient-based local trajectory planning method for non-holonomic
// orchard robots" (Smooth-Planner, Table 1) and "Curvature-Constrained Motion Planning Method for
// Differential-Drive Mobile Robot Platforms" (the controller paper, Table 2).
#pragma once

#include <string>
#include <vector>

#include "orchard_nav/evaluation/avoidance_metrics.hpp"
#include "orchard_nav/evaluation/polyline.hpp"
#include "orchard_nav/evaluation/waypoint_metrics.hpp"

namespace orchard_nav::evaluation {

/// Writes one row per sample with the header
///   t,x,y,theta,v,omega,lateral_deviation,heading_deviation,path_heading,station,curvature
/// (SI units; curvature = ω/v, "nan" where |v| < curvature_min_speed, see twistCurvature()).
/// @throws std::runtime_error containing the path when the file cannot be written.
void writeTrajectoryCsv(const std::string& path, const Trajectory& trajectory,
                        const Polyline& task_path, double curvature_min_speed = 0.05);

/// Markdown table of the Smooth-Planner metrics: mean ± sample std over `trials` beside the
/// paper's Table 1 (rows without a paper value show "—"); values "n/a" when not computable.
std::string avoidanceSummaryTable(const std::vector<AvoidanceMetrics>& trials);

/// Markdown table with one row per trial (the numbers behind avoidanceSummaryTable()).
std::string avoidanceTrialsTable(const std::vector<AvoidanceMetrics>& trials);

/// Markdown table with one row per trial of the manoeuvre's stations (x at the start, the peak,
/// the obstacle cleared, the end) and both legs: the paper's span and the return (AvoidanceSpan).
std::string avoidanceStationsTable(const std::vector<AvoidanceMetrics>& trials);

/// One executed waypoint run of the controller experiment.
struct WaypointRun {
  std::string pattern;     // "straight", "curved", "zigzag"
  double spacing = 1.0;    // waypoint spacing [m]
  std::string controller;  // "clipped_p2p", "unclipped_p2p", "pure_pursuit"
  WaypointMetrics metrics;
};

/// Markdown table of the controller metrics, one row per (pattern, spacing, controller) in the
/// order first seen: our mean ± std over its runs beside the paper's Table 2 value.
std::string waypointTable(const std::vector<WaypointRun>& runs);

/// Formats mean ± std with `decimals` decimals; "n/a" for a NaN mean, no "± …" for a NaN std.
std::string formatMeanStd(double mean, double stddev, int decimals = 3);

/// Writes `text` to `path`. @throws std::runtime_error containing the path on failure.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace orchard_nav::evaluation
