// Table 2 of "Curvature-Constrained Motion Planning Method for Differential-Drive Mobile Robot
// Platforms" (the controller paper) as the report shows it: the closest approach to the
// continuous trajectory as the headline, the paper's formula on 0.2 s samples beside it, and
// the same matrix under other conditions (localisation noise, κmax) as extra columns.
#pragma once

#include <string>
#include <vector>

#include "orchard_nav/evaluation/waypoint_metrics.hpp"

namespace orchard_nav::evaluation {

/// One evaluated run of the controller experiment.
struct WaypointRunEvaluation {
  std::string pattern;     ///< "straight", "curved", "zigzag"
  double spacing = 1.0;    ///< waypoint spacing [m]
  std::string controller;  ///< "clipped_p2p", "unclipped_p2p", "pure_pursuit"
  WaypointTrialEvaluation evaluation;
};

/// The runs of one condition (a whole pattern matrix), with its name.
struct WaypointCondition {
  std::string name;
  std::vector<WaypointRunEvaluation> runs;
};

/// Markdown table, one row per (pattern, spacing, controller) of `headline` in the order first
/// seen, mean ± std over its runs: MAE, RMSE, max of the closest approach to the continuous
/// trajectory (ClosestApproach::kSegments, full rate) beside the paper's Table 2; the MAE by the
/// paper's formula on the 0.2 s samples; κmax of the 0.2 s geometry beside the paper's; κmax of
/// ω/v; then, for every entry of `others`, the continuous MAE of the same row under that
/// condition ("—" where it has no such row).
std::string waypointHeadlineTable(const WaypointCondition& headline,
                                  const std::vector<WaypointCondition>& others = {});

/// Markdown table of where each run's κmax (0.2 s geometry) occurs: time since the start, the
/// share of the run's duration, and the distance to the nearest and to the last waypoint, so a
/// reader tells start-up, waypoint switching and the final approach apart.
/// @pre waypoints[i] are the waypoints of labels[i]'s run; all three vectors have one size.
std::string kappaPeakTable(const std::vector<std::string>& labels,
                           const std::vector<WaypointTrialEvaluation>& runs,
                           const std::vector<double>& durations,
                           const std::vector<std::vector<Point2>>& waypoints);

}  // namespace orchard_nav::evaluation
