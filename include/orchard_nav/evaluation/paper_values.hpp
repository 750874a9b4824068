// The numbers the two papers report, to print beside ours: "Smooth-Planner: a robust gradient-based
// local trajectory planning method for non-holonomic orchard robots" (Smooth-Planner) and
// "Curvature-Constrained Motion Planning Method for Differential-Drive Mobile Robot Platforms" (the
// controller paper). Each constant cites where in its paper it comes from (the texts are in
// shared/papers/).
#pragma once

#include <cstddef>
#include <string>

namespace orchard_nav::evaluation::paper {

struct MeanStd {
  double mean;
  double stddev;
};

// --- Smooth-Planner (local planner paper), Results --------------------------------------------
// "Experimental Setup": row spacing 4.5 m, plant spacing 1.5 m, logs at 0.2 s, 0.6 m/s.
inline constexpr double kRowSpacing = 4.5;
inline constexpr double kRowHalfWidth = 2.25;  // "the operational boundary lies at 2.25 m"
inline constexpr double kPlantSpacing = 1.5;
inline constexpr double kForwardSpeed = 0.6;
inline constexpr double kLogPeriod = 0.2;
inline constexpr int kTrials = 10;  // Table 1, "(N=10)"

// Table 1 "Statistical Metrics of Obstacle Avoidance Performance (N=10)", Mean and Std. Dev.
inline constexpr MeanStd kMaxLateralDeviation{1.32, 0.08};  // "Max. Lateral Deviation(m)"
inline constexpr MeanStd kMinSafetyMargin{0.90, 0.07};      // "Min. Safety Margin(m)"
inline constexpr MeanStd kAvoidanceDuration{9.65, 0.15};    // "Avoidance Duration(s)"
inline constexpr MeanStd kPathLength{4.12, 0.05};           // "Total Path Length(m)"

// "Local Obstacle Avoidance Performance", the representative run of Figs. 6-8.
inline constexpr double kRepresentativeAvoidanceStartX = 4.35;      // Fig. 6 text, m
inline constexpr double kRepresentativeAvoidanceEndX = 8.32;        // Fig. 6 text, m
inline constexpr double kRepresentativeMaxHeadingDeviation = 1.07;  // Fig. 7 text, rad
inline constexpr double kRepresentativeMaxHeadingTime = 9.4;        // Fig. 7 text, s
inline constexpr double kRepresentativeMaxLateralDeviation = 1.34;  // Fig. 8 text, m
inline constexpr double kBaselineStraightLateralError = 0.03;       // "less than 3.0 cm"

// --- Curvature-constrained controller paper ----------------------------------------------------
// Table 1 "Main controller parameters used in the field experiments".
inline constexpr double kControllerKappaMax = 10.0;  // rad/m (R_min = 0.10 m)

/// One row of Table 2 "Field-test comparison of waypoint proximity errors and peak curvature
/// computed from recorded rosbags" (one representative run per row, not a mean).
struct ControllerRow {
  const char* pattern;     // "straight", "curved", "zigzag"
  double spacing;          // waypoint spacing [m]: 2.0 sparse, 1.0 medium, 0.5 dense
  const char* controller;  // "clipped_p2p" (proposed), "unclipped_p2p", "pure_pursuit"
  double mae, rmse, max;   // [m]
  double kappa_max;        // [rad/m]
};

inline constexpr std::size_t kControllerRowCount = 27;
extern const ControllerRow kControllerTable[kControllerRowCount];

/// The Table 2 row for (pattern, spacing, controller), or nullptr. Spacing matches within 1 mm.
const ControllerRow* findControllerRow(const std::string& pattern, double spacing,
                                       const std::string& controller);

}  // namespace orchard_nav::evaluation::paper
