// orchard_nav_closed_loop: an orchard_avoidance scenario through the core libraries in one
// process, without DDS (closed_loop.hpp), with the runner's metrics and done criteria.
//
//   orchard_nav_closed_loop params/scenarios/ci_smoke.yaml [--trials N] [--first K] [--variant V]
//                           [--csv DIR]
//
// Prints one line per trial and the checks; exit status 0 when every check passes, 1 when one
// fails, 2 for a bad scenario or command line.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "orchard_nav/closed_loop/scenario_config.hpp"
#include "orchard_nav/evaluation/avoidance_metrics.hpp"
#include "orchard_nav/evaluation/report_tables.hpp"
#include "orchard_nav/runner/scene.hpp"

namespace cl = orchard_nav::closed_loop;
namespace ev = orchard_nav::evaluation;

namespace {

struct Checks {
  int failed = 0;
  void check(bool ok, const std::string& what) {
    std::cout << "  " << (ok ? "PASS " : "FAIL ") << what << "\n";
    if (!ok) ++failed;
  }
};

std::string fixed(double v, int digits = 3) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs an orchard_avoidance scenario through the core libraries in one process"};
  std::string file;
  int trials = 0;
  int first = 0;
  std::string csv_dir;
  app.add_option("scenario", file, "scenario file (kind: orchard_avoidance)")->required();
  app.add_option("--trials", trials, "number of trials (default: the scenario's)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--first", first, "index of the first trial (its seed as the runner picks it)")
      ->check(CLI::Range(0, 1000));
  std::string variant;
  app.add_option("--variant", variant, "run this one of the scenario's variants");
  app.add_option("--csv", csv_dir, "write DIR/trial_KK.csv (full-rate ground truth)");
  CLI11_PARSE(app, argc, argv);

  orchard_nav::runner::Scenario scenario;
  try {
    scenario = orchard_nav::runner::loadScenario(file);
    if (trials == 0) trials = scenario.trials;
    cl::configFromScenario(scenario, first, variant);
  } catch (const std::exception& e) {
    std::cerr << "orchard_nav_closed_loop: " << e.what() << "\n";
    return 2;
  }
  if (!csv_dir.empty()) std::filesystem::create_directories(csv_dir);

  Checks checks;
  for (int k = first; k < first + trials; ++k) {
    const cl::ClosedLoopConfig config = cl::configFromScenario(scenario, k, variant);
    const cl::ClosedLoopResult r = cl::runClosedLoop(config);
    const orchard_nav::sim::World world(config.world, config.world_seed);
    const auto scene = orchard_nav::runner::sceneGeometry(scenario, world);
    ev::AvoidanceParameters parameters;
    parameters.row_half_width = scenario.row_half_width;
    parameters.deviation_threshold = scenario.deviation_threshold;
    parameters.merge_gap = scenario.merge_gap;
    const ev::AvoidanceTrialEvaluation m = ev::evaluateAvoidanceTrial(
        r.ground_truth, {*scene.task_path, scene.obstacles, scene.footprint}, parameters);
    std::cout << "trial " << k + 1 << " (seed " << config.seed << "): " << cl::toString(r.end)
              << " at " << fixed(r.end_time, 1) << " s; max|e| "
              << fixed(m.logged.max_abs_lateral_deviation) << " m, margin "
              << fixed(m.logged.paper_safety_margin) << " m, clearance "
              << fixed(m.full_rate.min_footprint_clearance) << " m ("
              << m.full_rate.nearest_obstacle << "), after "
              << fixed(m.logged.post_avoidance_max_abs_lateral_deviation) << " m, manoeuvre "
              << fixed(m.logged.avoidance_duration, 1) << " s / "
              << fixed(m.logged.avoidance_path_length, 2) << " m, paper's span x "
              << fixed(m.full_rate.span.start_station, 2) << " -> "
              << fixed(m.full_rate.span.clear_station, 2) << " (peak "
              << fixed(m.full_rate.span.peak_station, 2) << ", end "
              << fixed(m.full_rate.span.end_station, 2) << ") "
              << fixed(m.full_rate.span.paper_duration, 2) << " s / "
              << fixed(m.full_rate.span.paper_path_length, 2) << " m; planner";
    for (const auto& [status, count] : r.planner_status_counts) {
      std::cout << " " << status << " " << count;
    }
    std::cout << "\n";
    for (const auto& f : r.planner_failures) std::cout << "    " << f << "\n";
    const std::string who = "trial " + std::to_string(k + 1) + ": ";
    checks.check(r.end == cl::TrialEnd::kGoal, who + "reached the goal");
    checks.check(!m.full_rate.collision && r.end != cl::TrialEnd::kCollision, who + "no collision");
    checks.check(m.logged.paper_safety_margin >= scenario.checks.min_safety_margin,
                 who + "min safety margin >= " + fixed(scenario.checks.min_safety_margin, 2));
    checks.check(
        m.logged.avoidance_detected &&
            m.logged.post_avoidance_max_abs_lateral_deviation <= scenario.checks.return_tolerance,
        who + "back within " + fixed(scenario.checks.return_tolerance, 2) + " m of the path");
    if (!csv_dir.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "/trial_%02d.csv", k + 1);
      ev::writeTrajectoryCsv(csv_dir + name, r.ground_truth, *scene.task_path);
    }
  }
  std::cout << (checks.failed == 0 ? "all checks passed"
                                   : std::to_string(checks.failed) + " checks failed")
            << "\n";
  return checks.failed == 0 ? 0 : 1;
}
