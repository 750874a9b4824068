// Evaluation of each trial and the report folder of a run (internal to the runner).
#pragma once

#include <optional>
#include <string>

#include "orchard_nav/evaluation/clearance.hpp"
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

}  // namespace orchard_nav::runner
