// The waypoint_patterns report: Table 2 of "Curvature-Constrained Motion Planning Method for
// Differential-Drive Mobile Robot Platforms" under each condition of the scenario, where the
// executed curvature peaks, the checks and the plots.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "orchard_nav/evaluation/waypoint_tables.hpp"
#include "report.hpp"

namespace orchard_nav::runner {
namespace {

// Five 50 Hz ground-truth periods.
constexpr double kMaxRecordingGap = 0.1;

std::string fixed(double v, int decimals) {
  char text[48];
  std::snprintf(text, sizeof(text), "%.*f", decimals, v);
  return text;
}

evaluation::TimeSeries curvatureSeries(const evaluation::Trajectory& trajectory,
                                       const std::string& label) {
  evaluation::TimeSeries series;
  series.label = label;
  for (const auto& s : trajectory) {
    series.t.push_back(s.t - trajectory.front().t);
    series.y.push_back(std::abs(s.v) < 0.05 ? std::nan("") : s.omega / s.v);
  }
  return series;
}

std::string conditionsTable(const Scenario& s) {
  std::string t =
      "| condition | sim localisation_profile | track_controller min_turning_radius (kappa max) "
      "|\n|---|---|---|\n";
  for (const auto& c : s.matrix.conditions) {
    t += "| " + c.name + " | " +
         (c.localisation_profile.empty() ? "scenario's sim section" : c.localisation_profile) +
         " | " +
         (c.min_turning_radius > 0.0 ? fixed(c.min_turning_radius, 2) + " m (" +
                                           fixed(1.0 / c.min_turning_radius, 2) + " rad/m)"
                                     : std::string("params/track_controller.yaml")) +
         " |\n";
  }
  return t;
}

void plots(const Scenario& s, const RunOptions& o, const std::vector<const TrialRecord*>& trials,
           std::ostringstream& md) {
  std::map<std::string, std::vector<const TrialRecord*>> groups;
  std::vector<std::string> order;
  for (const TrialRecord* r : trials) {
    char key[64];
    std::snprintf(key, sizeof(key), "%s_%.1fm", r->pattern.c_str(), r->spacing);
    if (groups.count(key) == 0) order.push_back(key);
    groups[key].push_back(r);
  }
  for (const auto& key : order) {
    std::vector<evaluation::LabelledTrajectory> paths;
    std::vector<evaluation::TimeSeries> curvature;
    for (const TrialRecord* r : groups[key]) {
      if (!r->evaluated) continue;
      paths.push_back({r->controller, evaluation::resampleUniform(r->result.trajectory)});
      curvature.push_back(curvatureSeries(r->result.trajectory, r->controller));
    }
    if (paths.empty()) continue;
    const auto& waypoints = groups[key].front()->waypoint_positions;
    plotted(evaluation::plotTopDown(o.out_dir + "/trajectories_" + key + ".png",
                                    key + ": trajectories per controller", paths, waypoints, {},
                                    waypoints),
            "trajectories_" + key + ".png", md, key + " trajectories");
    plotted(evaluation::plotTimeSeries(o.out_dir + "/curvature_" + key + ".png",
                                       key + ": curvature omega/v", "kappa [rad/m]", curvature,
                                       {s.checks.kappa_max, -s.checks.kappa_max}),
            "curvature_" + key + ".png", md, key + " curvature over time (dashed: ±kappa max)");
  }
}

}  // namespace

void waypointPatternsReport(const Scenario& s, const RunOptions& o, RunOutcome& outcome,
                            std::ostringstream& md) {
  std::vector<evaluation::WaypointCondition> conditions;
  for (const auto& c : s.matrix.conditions) conditions.push_back({c.name, {}});
  std::vector<std::vector<const TrialRecord*>> trials_of(conditions.size());
  for (const auto& r : outcome.trials) {
    for (std::size_t i = 0; i < conditions.size(); ++i) {
      if (conditions[i].name != r.condition) continue;
      trials_of[i].push_back(&r);
      if (r.evaluated) {
        conditions[i].runs.push_back({r.pattern, r.spacing, r.controller, r.waypoints});
      }
    }
  }
  const std::vector<evaluation::WaypointCondition> others(conditions.begin() + 1, conditions.end());
  outcome.summary_markdown =
      "Waypoint errors (closest approach to the continuous trajectory; the paper's formula on "
      "0.2 s samples beside it) and kappa max, condition " +
      conditions.front().name + ", ours beside the paper's Table 2:\n\n" +
      evaluation::waypointHeadlineTable(conditions.front(), others);
  md << "## Table 2 of \"Curvature-Constrained Motion Planning Method for Differential-Drive "
        "Mobile Robot Platforms\"\n\nEach condition runs the whole matrix:\n\n"
     << conditionsTable(s) << "\n"
     << outcome.summary_markdown << "\n";
  for (std::size_t i = 1; i < conditions.size(); ++i) {
    md << "### Condition " << conditions[i].name << "\n\n"
       << evaluation::waypointHeadlineTable(conditions[i]) << "\n";
  }
  md << "## Where kappa max occurs (0.2 s geometry)\n\n";
  for (std::size_t i = 0; i < conditions.size(); ++i) {
    std::vector<std::string> labels;
    std::vector<evaluation::WaypointTrialEvaluation> runs;
    std::vector<double> durations;
    std::vector<std::vector<evaluation::Point2>> waypoints;
    for (const TrialRecord* r : trials_of[i]) {
      if (!r->evaluated) continue;
      labels.push_back(r->label);
      runs.push_back(r->waypoints);
      durations.push_back(r->result.trajectory.back().t - r->result.trajectory.front().t);
      waypoints.push_back(r->waypoint_positions);
    }
    md << evaluation::kappaPeakTable(labels, runs, durations, waypoints) << "\n";
  }

  for (const auto& r : outcome.trials) {
    check(outcome, r.result.reached_goal,
          r.label + ": reached the last waypoint (" + r.result.end_reason + ")");
    // The metrics join consecutive samples by straight segments: a gap in the recording would
    // be measured as a straight drive.
    double gap = 0.0;
    for (std::size_t k = 1; k < r.result.trajectory.size(); ++k) {
      gap = std::max(gap, r.result.trajectory[k].t - r.result.trajectory[k - 1].t);
    }
    check(outcome, gap <= kMaxRecordingGap,
          r.label + ": ground truth recorded without gaps (largest " + fixed(gap, 2) +
              " s <= " + fixed(kMaxRecordingGap, 2) + " s)");
    if (r.controller != "clipped_p2p" || !r.evaluated) continue;
    const double k = r.waypoints.logged.kappa_max_geometric;
    check(outcome, !(k > s.checks.kappa_max),
          r.label + ": kappa max " + fixed(k, 2) + " rad/m <= " + fixed(s.checks.kappa_max, 1) +
              " rad/m (geometric, 0.2 s samples)");
  }

  md << "## Plots (condition " << conditions.front().name << ")\n\n";
  plots(s, o, trials_of.front(), md);
}

}  // namespace orchard_nav::runner
