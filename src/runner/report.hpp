// Evaluation of each trial and the report folder of a run (internal to the runner).
#pragma once

#include <optional>
#include <sstream>
#include <string>

#include "orchard_nav/evaluation/clearance.hpp"
#include "orchard_nav/evaluation/gnuplot_plots.hpp"
#include "orchard_nav/evaluation/polyline.hpp"
#include "orchard_nav/runner/scenario_runner.hpp"
#include "orchard_nav/runner/scene.hpp"
#include "orchard_nav/sim/world.hpp"

namespace orchard_nav::runner {

/// Computes the trial's metrics (record.evaluated = false when too few samples) and writes
/// out_dir/record.folder/trajectory.csv (full rate) and trajectory_0.2s.csv.
void evaluateTrial(const Scenario& scenario, const SceneGeometry& scene, const std::string& out_dir,
                   TrialRecord& record);

/// Writes out_dir/report.md and the plots; fills outcome.summary_markdown and the checks.
void writeReport(const Scenario& scenario, const SceneGeometry& scene, const RunOptions& options,
                 RunOutcome& outcome);

/// Appends "PASS text" / "FAIL text" to the checks; a failure clears all_checks_passed.
void check(RunOutcome& outcome, bool ok, const std::string& text);

/// Embeds a drawn plot in `md`, or says why it was not drawn.
void plotted(const evaluation::PlotOutcome& plot, const std::string& file, std::ostringstream& md,
             const std::string& caption);

/// The waypoint_patterns sections of the report (waypoint_report.cpp): Table 2 per condition,
/// where the curvature peaks are, the checks and the plots.
void waypointPatternsReport(const Scenario& scenario, const RunOptions& options,
                            RunOutcome& outcome, std::ostringstream& md);

}  // namespace orchard_nav::runner
