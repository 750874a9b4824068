#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "orchard_nav/evaluation/gnuplot_plots.hpp"
#include "orchard_nav/evaluation/paper_values.hpp"
#include "orchard_nav/evaluation/path_errors.hpp"
#include "orchard_nav/evaluation/report_tables.hpp"
#include "orchard_nav/geometry/pose2d.hpp"
#include "orchard_nav/runner/scene.hpp"
#include "variant_table.hpp"

namespace orchard_nav::runner {

void plotted(const evaluation::PlotOutcome& plot, const std::string& file, std::ostringstream& md,
             const std::string& caption) {
  if (plot.ok) {
    md << "![" << caption << "](" << file << ")\n\n";
  } else {
    md << "*" << caption << ": not drawn (" << plot.message << ")*\n\n";
  }
}

void check(RunOutcome& outcome, bool ok, const std::string& text) {
  outcome.check_lines.push_back(std::string(ok ? "PASS " : "FAIL ") + text);
  if (!ok) outcome.all_checks_passed = false;
}

namespace {

std::string fixed(double v, int decimals = 3) {
  char text[48];
  std::snprintf(text, sizeof(text), "%.*f", decimals, v);
  return text;
}

evaluation::Polyline waypointPolyline(const std::vector<evaluation::Point2>& points) {
  return evaluation::Polyline(points);
}

// Lateral and heading deviation over time of a trajectory against a polyline.
void deviationSeries(const evaluation::Trajectory& trajectory, const evaluation::Polyline& path,
                     const std::string& label, evaluation::TimeSeries& lateral,
                     evaluation::TimeSeries& heading) {
  lateral.label = heading.label = label;
  for (const auto& s : trajectory) {
    const auto p = path.project(s.x, s.y);
    lateral.t.push_back(s.t - trajectory.front().t);
    lateral.y.push_back(p.lateral);
    heading.t.push_back(s.t - trajectory.front().t);
    heading.y.push_back(wrapAngle(s.theta - p.heading));
  }
}

std::string outcomesTable(const std::vector<TrialRecord>& trials) {
  std::ostringstream t;
  t << "| trial | seed | end | sim time [s] | samples | messages in trial.mcap | folder |\n"
       "|---|---|---|---|---|---|---|\n";
  for (const auto& r : trials) {
    t << "| " << r.label << " | " << r.seed << " | " << r.result.end_reason << " | "
      << fixed(r.result.duration, 1) << " | " << r.result.trajectory.size() << " | "
      << r.result.recorded_messages << " | [" << r.folder << "](" << r.folder << ") |\n";
  }
  return t.str();
}

// The report of the trials of one variant (all trials when the scenario has no variants).
void avoidanceVariantReport(const Scenario& s, const SceneGeometry& scene, const RunOptions& o,
                            const std::string& variant, RunOutcome& outcome,
                            std::ostringstream& md) {
  const std::string title = variant.empty() ? "" : " — variant " + variant;
  const std::string suffix = variant.empty() ? "" : "_" + variant;
  std::vector<evaluation::AvoidanceMetrics> logged, full;
  std::vector<evaluation::LabelledTrajectory> paths;
  std::vector<evaluation::TimeSeries> lateral, heading;
  std::vector<const TrialRecord*> trials;
  for (const auto& r : outcome.trials) {
    if (r.variant == variant) trials.push_back(&r);
  }
  for (const TrialRecord* t : trials) {
    const TrialRecord& r = *t;
    if (!r.evaluated) continue;
    logged.push_back(r.avoidance.logged);
    full.push_back(r.avoidance.full_rate);
    const auto sampled = evaluation::resampleUniform(r.result.trajectory);
    paths.push_back({r.label, sampled});
    lateral.emplace_back();
    heading.emplace_back();
    deviationSeries(sampled, *scene.task_path, r.label, lateral.back(), heading.back());
  }
  const std::string summary =
      (variant.empty() ? std::string("Summary") : "Variant " + variant + ": summary") + " over " +
      std::to_string(logged.size()) + " trials (0.2 s samples, as Smooth-Planner logs):\n\n" +
      evaluation::avoidanceSummaryTable(logged);
  outcome.summary_markdown += (outcome.summary_markdown.empty() ? "" : "\n") + summary;
  md << "## Table 1 of \"Smooth-Planner: a robust gradient-based local trajectory planning method "
        "for non-holonomic orchard robots\": mean ± std beside the paper"
     << title << "\n\n"
     << summary << "\n";
  md << "The same at the full ground-truth rate:\n\n"
     << evaluation::avoidanceSummaryTable(full) << "\n## Per trial (0.2 s samples)" << title
     << "\n\n"
     << evaluation::avoidanceTrialsTable(logged) << "\n## Per trial (full rate)" << title << "\n\n"
     << evaluation::avoidanceTrialsTable(full) << "\n## Stations and spans per trial (full rate)"
     << title << "\n\n"
     << "The paper's span runs from the start of the manoeuvre to the obstacle cleared (the "
        "robot's "
        "centre past the obstacle's far end), the full excursion on to the end of the return "
        "(docs/metrics.md). The paper's 9.65 s and 4.12 m do not fit each other at its 0.6 m/s "
        "(4.12 m take 6.9 s; 9.65 s cover 5.8 m).\n\n"
     << evaluation::avoidanceStationsTable(full) << "\n";

  for (const TrialRecord* t : trials) {
    const TrialRecord& r = *t;
    if (!r.checked) continue;
    const std::string who = r.label + ": ";
    check(outcome, r.result.reached_goal, who + "reached the goal (" + r.result.end_reason + ")");
    check(outcome, !r.result.collided && r.evaluated && !r.avoidance.full_rate.collision,
          who + "no collision (sim contact report and footprint clearance " +
              (r.evaluated ? fixed(r.avoidance.full_rate.min_footprint_clearance) : "n/a") +
              " m at full rate)");
    if (!r.evaluated) continue;
    check(outcome, r.avoidance.logged.paper_safety_margin >= s.checks.min_safety_margin,
          who + "min safety margin " + fixed(r.avoidance.logged.paper_safety_margin) +
              " m >= " + fixed(s.checks.min_safety_margin, 2) + " m");
    check(outcome,
          r.avoidance.logged.avoidance_detected &&
              r.avoidance.logged.post_avoidance_max_abs_lateral_deviation <=
                  s.checks.return_tolerance,
          who + "back on the task path after the obstacle: max |e| after the manoeuvre " +
              fixed(r.avoidance.logged.post_avoidance_max_abs_lateral_deviation) +
              " m <= " + fixed(s.checks.return_tolerance, 2) + " m" +
              (r.avoidance.logged.avoidance_detected ? "" : " (no manoeuvre detected)"));
  }

  md << "## Plots" << title << "\n\n";
  const std::vector<evaluation::Point2> task = scene.task_path->vertices();
  const std::string name = s.name + (variant.empty() ? "" : " " + variant);
  plotted(
      evaluation::plotTopDown(o.out_dir + "/trajectories" + suffix + ".png",
                              name + ": trajectories over the rows", paths, task, scene.obstacles),
      "trajectories" + suffix + ".png", md, "Trajectories over the rows and the obstacle");
  plotted(evaluation::plotTimeSeries(o.out_dir + "/heading_deviation" + suffix + ".png",
                                     name + ": heading deviation", "heading - path heading [rad]",
                                     heading, {0.0}),
          "heading_deviation" + suffix + ".png", md, "Heading deviation over time");
  plotted(evaluation::plotTimeSeries(o.out_dir + "/lateral_deviation" + suffix + ".png",
                                     name + ": lateral deviation", "lateral deviation [m]", lateral,
                                     {0.0, s.row_half_width, -s.row_half_width}),
          "lateral_deviation" + suffix + ".png", md,
          "Lateral deviation over time (dashed: path and row boundary)");
}

void avoidanceReport(const Scenario& s, const SceneGeometry& scene, const RunOptions& o,
                     RunOutcome& outcome, std::ostringstream& md) {
  std::vector<std::string> variants;  // in run order; one empty name without variants
  for (const auto& r : outcome.trials) {
    if (std::find(variants.begin(), variants.end(), r.variant) == variants.end()) {
      variants.push_back(r.variant);
    }
  }
  if (!s.variants.empty()) {
    md << "## Variants side by side (Table 1 metrics on 0.2 s samples, mean ± std; goal rate "
          "and collisions over the trials)\n\n"
       << variantsTable(outcome.trials, variants) << "\n";
  }
  for (const auto& v : variants) avoidanceVariantReport(s, scene, o, v, outcome, md);
}

}  // namespace

void evaluateTrial(const Scenario& s, const SceneGeometry& scene, const std::string& out_dir,
                   TrialRecord& r) {
  const auto& trajectory = r.result.trajectory;
  if (trajectory.size() < 3) return;
  const std::string folder = out_dir + "/" + r.folder;
  if (s.kind == ScenarioKind::kOrchardAvoidance) {
    evaluation::AvoidanceParameters parameters;
    parameters.row_half_width = s.row_half_width;
    parameters.deviation_threshold = s.deviation_threshold;
    parameters.merge_gap = s.merge_gap;
    r.avoidance = evaluation::evaluateAvoidanceTrial(
        trajectory, {*scene.task_path, scene.obstacles, scene.footprint}, parameters);
    evaluation::writeTrajectoryCsv(folder + "/trajectory.csv", trajectory, *scene.task_path);
    evaluation::writeTrajectoryCsv(folder + "/trajectory_0.2s.csv",
                                   evaluation::resampleUniform(trajectory), *scene.task_path);
  } else {
    r.waypoints = evaluation::evaluateWaypointTrial(trajectory, r.waypoint_positions);
    const auto path = waypointPolyline(r.waypoint_positions);
    evaluation::writeTrajectoryCsv(folder + "/trajectory.csv", trajectory, path);
    evaluation::writeTrajectoryCsv(folder + "/trajectory_0.2s.csv",
                                   evaluation::resampleUniform(trajectory), path);
  }
  r.evaluated = true;
}

void writeReport(const Scenario& s, const SceneGeometry& scene, const RunOptions& o,
                 RunOutcome& outcome) {
  outcome.all_checks_passed = !outcome.trials.empty() && !outcome.interrupted;
  std::ostringstream md;
  md << "# " << s.name << " (" << toString(s.kind) << ")\n\n"
     << "Command: `" << o.command_line << "`  \nScenario file: `" << s.file << "`  \n"
     << "Trials run: " << outcome.trials.size() << (outcome.interrupted ? " (interrupted)" : "")
     << "; each folder holds the node logs, `world.yaml` (the sim's world file), `trial.mcap` "
        "(every topic, ROS 2 MCAP profile) and `trajectory.csv` / `trajectory_0.2s.csv` (ground "
        "truth at full rate / resampled at 0.2 s).\n\n"
     << outcomesTable(outcome.trials) << "\n";
  std::ostringstream body;
  if (s.kind == ScenarioKind::kOrchardAvoidance) {
    avoidanceReport(s, scene, o, outcome, body);
  } else {
    waypointPatternsReport(s, o, outcome, body);
  }
  md << "## Checks (done criteria)\n\n";
  for (const auto& line : outcome.check_lines) md << "- " << line << "\n";
  md << "\n" << body.str();
  md << "\nMetric definitions: docs/metrics.md. Scenario keys: docs/scenarios.md.\n";
  outcome.report_path = o.out_dir + "/report.md";
  evaluation::writeTextFile(outcome.report_path, md.str());
}

}  // namespace orchard_nav::runner
