// Plots for the report, drawn by gnuplot run as a subprocess (Debian: gnuplot-nox, whose
// pngcairo terminal is used, with the libgd png terminal as fallback). Each plot writes
// NAME.gp (a self-contained script with inline data blocks, re-runnable by hand) beside
// NAME.png. When gnuplot is missing the functions return ok = false with a message saying so;
// they never throw for that, so tables and CSVs are still written.
#pragma once

#include <string>
#include <vector>

#include "orchard_nav/evaluation/clearance.hpp"
#include "orchard_nav/evaluation/trajectory.hpp"

namespace orchard_nav::evaluation {

/// Whether gnuplot can be run, and with which PNG terminal.
struct GnuplotStatus {
  bool available = false;
  std::string terminal;  // "pngcairo" or "png"
  std::string message;   // why not, when unavailable
};

/// Probes `gnuplot` on PATH (runs it twice with -e "set terminal ...").
GnuplotStatus detectGnuplot();

struct PlotOutcome {
  bool ok = false;
  std::string message;  // what went wrong (gnuplot missing, its error output)
};

struct LabelledTrajectory {
  std::string label;
  Trajectory trajectory;
};

struct TimeSeries {
  std::string label;
  std::vector<double> t;
  std::vector<double> y;  // same size as t; NaN entries are drawn as gaps
};

/// Top-down view with equal axes: the trajectories, the task path (dashed), the waypoints
/// (black crosses), obstacles (red) and trunks (brown).
PlotOutcome plotTopDown(const std::string& png_path, const std::string& title,
                        const std::vector<LabelledTrajectory>& trajectories,
                        const std::vector<Point2>& task_path, const Obstacles& obstacles,
                        const std::vector<Point2>& waypoints = {});

/// Curves y(t) on one set of axes (heading, lateral deviation, curvature, speed over time).
/// `reference` draws a horizontal dashed line at each given value (e.g. ±κmax).
PlotOutcome plotTimeSeries(const std::string& png_path, const std::string& title,
                           const std::string& y_label, const std::vector<TimeSeries>& series,
                           const std::vector<double>& reference = {});

}  // namespace orchard_nav::evaluation
