// `orchard_nav run`: the trials of a scenario one after another (fresh node processes, own
// seed, own folder with node logs, trial.mcap, world.yaml and trajectory CSVs), then the
// report (report.md with the tables beside the papers' values, gnuplot plots).
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "orchard_nav/evaluation/avoidance_metrics.hpp"
#include "orchard_nav/evaluation/report_tables.hpp"
#include "orchard_nav/runner/scenario.hpp"
#include "orchard_nav/runner/trial.hpp"

namespace orchard_nav::runner {

struct RunOptions {
  std::string out_dir;       ///< report folder (created)
  std::string bin_dir;       ///< node executables
  std::string params_dir;    ///< sim.yaml, planner.yaml, ... of the source tree
  std::string command_line;  ///< how the run was started, quoted in the report
  int domain_id = 0;
  int trials_override = 0;  ///< > 0 replaces the scenario's trial count (--trials)
  std::string keystore;     ///< TrialConfig::keystore of every trial (--keystore); empty: none
  const std::atomic<bool>* stop_requested = nullptr;
  /// A trial's progress: trial k (1-based) of n, its label, and the trial's status line.
  std::function<void(int k, int n, const std::string& label, const std::string& status)> progress;
  /// One line per finished trial and for notes (e.g. which obstacle source is used).
  std::function<void(const std::string&)> note;
};

/// What happened in one trial, as the report lists it.
struct TrialRecord {
  std::string label;   ///< "trial 3", "zigzag 0.5 m clipped_p2p"
  std::string folder;  ///< relative to out_dir
  std::int64_t seed = 0;
  TrialResult result;
  bool evaluated = false;
  evaluation::AvoidanceTrialEvaluation avoidance;  ///< orchard_avoidance
  evaluation::WaypointTrialEvaluation waypoints;   ///< waypoint_patterns
  std::string pattern, controller;
  std::string condition;  ///< PatternCondition::name
  double spacing = 0.0;
  std::string variant;  ///< orchard_avoidance: the ScenarioVariant's name, empty without variants
  bool checked = true;  ///< whether the done criteria apply (ScenarioVariant::checked)
  std::vector<evaluation::Point2> waypoint_positions;
};

struct RunOutcome {
  std::vector<TrialRecord> trials;
  std::string summary_markdown;  ///< the table(s) printed on stdout
  std::string report_path;
  bool interrupted = false;
  bool all_checks_passed = false;
  std::vector<std::string> check_lines;  ///< "PASS ..." / "FAIL ..."
};

/// Runs every trial and writes the report. @throws std::runtime_error / std::invalid_argument
/// for a folder that cannot be written or a node that cannot be started.
RunOutcome runScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace orchard_nav::runner
