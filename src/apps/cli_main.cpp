// orchard_nav: the user's command line.
//   orchard_nav demo [--pattern curved|straight|zigzag] [--spacing 1.0] [--controller MODE]
//                    [--rtf 4] [--out DIR]
// runs one waypoint-following trial of the controller paper over Fast DDS: orchard_nav_sim and
// orchard_nav_track_controller as separate processes, the mission published by this process,
// progress while it runs, and the waypoint-error table at the end.
//   orchard_nav run SCENARIO.yaml [--trials N] [--out DIR] [--keystore KEYSTORE] [--check]
// runs a scenario (params/scenarios/, docs/scenarios.md): every trial with fresh node
// processes, then DIR/report.md with the tables beside the papers' values and the plots; the
// summary table is printed at the end. Exit status 0 only when every check of the report passed.
// --check only loads the scenario and checks its node parameters against the nodes' schemas.
// With --keystore (an SROS2 keystore, scripts/make_keystore.sh) every node runs secured in
// Enforce mode in its enclave /orchard_nav/<node>, and this process in /orchard_nav/runner.
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "orchard_nav/components/parameter_tables.hpp"
#include "orchard_nav/ros/context.hpp"
#include "orchard_nav/ros/domain_lock.hpp"
#include "orchard_nav/ros/signal_watcher.hpp"
#include "orchard_nav/runner/scenario_runner.hpp"
#include "orchard_nav/runner/waypoint_trial.hpp"

namespace fs = std::filesystem;
using namespace orchard_nav;

namespace {

std::string binDir() { return fs::canonical("/proc/self/exe").parent_path().string(); }

// params/ of the source tree: next to the build directory, or the working directory's.
// The run's closed world (sim and nodes) keeps its domain to itself on this host: a test, soak or
// other run holding it would mix its messages with ours (missions from elsewhere, another sim's
// odometry), so the run refuses to start instead.
ros::DomainLock claimDomain(int domain_id) {
  std::optional<ros::DomainLock> lock = ros::DomainLock::tryClaim(domain_id);
  if (!lock) {
    throw std::runtime_error("ROS domain " + std::to_string(domain_id) +
                             " is in use by another orchard_nav run, test or soak on this host (" +
                             ros::DomainLock::path(domain_id) + "): export another ROS_DOMAIN_ID");
  }
  return std::move(*lock);
}

std::string defaultParamsDir() {
  for (fs::path p = binDir(); !p.empty() && p != p.root_path(); p = p.parent_path()) {
    if (fs::exists(p / "params" / "sim.yaml")) return (p / "params").string();
  }
  return "params";
}

int runDemo(const runner::WaypointTrialConfig& config) {
  std::printf("orchard_nav demo: %s pattern, %.1f m spacing, %s, ROS_DOMAIN_ID=%d\n",
              controller::toString(config.pattern).c_str(), config.spacing,
              config.controller_mode.c_str(), config.domain_id);
  std::printf("starting orchard_nav_sim and orchard_nav_track_controller (logs in %s)\n",
              config.log_dir.c_str());
  const auto result = runner::runWaypointTrial(config, [](const std::string& line) {
    std::printf("  %s\n", line.c_str());
    std::fflush(stdout);
  });
  std::printf("\ntrial ended: %s after %.1f s of simulated time, %zu samples; recording %s\n",
              result.end_reason.c_str(), result.duration, result.trajectory.size(),
              config.mcap_path.c_str());
  if (result.trajectory.size() < 3) {
    std::printf("no trajectory recorded: did the simulator publish /sim/ground_truth?\n");
    return 1;
  }
  const auto& m = result.metrics.logged;
  std::printf("\n| metric (0.2 s samples) | value |\n|---|---|\n");
  std::printf("| waypoint error MAE [m] | %.3f |\n| waypoint error RMSE [m] | %.3f |\n", m.mae,
              m.rmse);
  std::printf("| waypoint error max [m] | %.3f (waypoint %zu) |\n", m.max, m.worst_waypoint);
  std::printf("| kappa max, geometric [rad/m] | %.2f |\n| kappa max, omega/v [rad/m] | %.2f |\n",
              m.kappa_max_geometric, m.kappa_max_twist);
  return result.reached_goal && !result.collided ? 0 : 1;
}

// This process's participant reads SROS2's variables as every node does; they are set here,
// before any participant exists. An inherited enclave override would put the runner in the
// wrong enclave: cleared (the runner names its own).
void secureThisProcess(const std::string& keystore) {
  for (const char* enclave : {"enclaves/orchard_nav/runner", "enclaves/orchard_nav/sim"}) {
    if (!fs::is_directory(fs::path(keystore) / enclave)) {
      throw std::runtime_error("--keystore " + keystore + ": no " + enclave +
                               " (make it with scripts/make_keystore.sh " + keystore + ")");
    }
  }
  setenv("ROS_SECURITY_ENABLE", "true", 1);
  setenv("ROS_SECURITY_STRATEGY", "Enforce", 1);
  setenv("ROS_SECURITY_KEYSTORE", keystore.c_str(), 1);
  unsetenv("ROS_SECURITY_ENCLAVE_OVERRIDE");
}

// Every `nodes.<node>.<key>` of the scenario and its variants against the node's schema, before
// a process starts: a misspelt or out-of-range override is named here, rather than found as a
// node that exits in every trial of a long run.
void checkNodeOverrides(const runner::Scenario& scenario) {
  const auto tables = components::parameterTables();
  std::string errors;
  const auto check = [&](const runner::NodeOverrides& overrides, const std::string& path) {
    for (const auto& [node, list] : overrides) {
      const components::NodeParameterTable* table = components::findTable(tables, node);
      for (const auto& [key, value] : list) {
        const std::string refusal =
            table == nullptr ? "no such node" : components::overrideRefusal(*table, key, value);
        if (!refusal.empty()) {
          errors += "\n  " + path + "." + node + "." + key + ": " + refusal;
        }
      }
    }
  };
  check(scenario.node_parameters, "nodes");
  for (const auto& variant : scenario.variants) {
    check(variant.node_parameters, "variants." + variant.name + ".nodes");
  }
  if (!errors.empty()) {
    throw std::invalid_argument(scenario.file + ": node parameters the nodes would refuse (see " +
                                "docs/parameters.md); nothing was started:" + errors);
  }
}

int runScenarioCommand(const std::string& file, int trials, const std::string& out,
                       const std::string& keystore, const std::string& command_line,
                       const std::atomic<bool>& stop) {
  const runner::Scenario scenario = runner::loadScenario(file);
  checkNodeOverrides(scenario);
  runner::RunOptions options;
  if (!keystore.empty()) {
    options.keystore = fs::canonical(keystore).string();
    secureThisProcess(options.keystore);
  }
  fs::create_directories(out);
  options.out_dir = fs::canonical(out).string();
  options.bin_dir = binDir();
  // params/ holding the scenario (params/scenarios/<name>.yaml), else the default search.
  std::string params_dir = defaultParamsDir();
  for (fs::path p = fs::absolute(file).parent_path(); !p.empty() && p != p.root_path();
       p = p.parent_path()) {
    if (fs::exists(p / "sim.yaml")) {
      params_dir = p.string();
      break;
    }
  }
  if (!fs::exists(fs::path(params_dir) / "sim.yaml")) {
    throw std::runtime_error("cannot find params/sim.yaml (run from the source tree)");
  }
  options.params_dir = fs::canonical(params_dir).string();
  options.command_line = command_line;
  options.domain_id = ros::resolveDomainId(-1);
  const ros::DomainLock domain_lock = claimDomain(options.domain_id);
  options.trials_override = trials;
  options.stop_requested = &stop;
  const bool tty = isatty(STDOUT_FILENO) != 0;
  options.progress = [tty](int k, int n, const std::string& label, const std::string& status) {
    if (tty) {
      std::printf("\r\033[K[%d/%d] %s  %s", k, n, label.c_str(), status.c_str());
    } else {
      std::printf("[%d/%d] %s  %s\n", k, n, label.c_str(), status.c_str());
    }
    std::fflush(stdout);
  };
  options.note = [tty](const std::string& line) {
    std::printf("%s%s\n", tty ? "\r\033[K" : "", line.c_str());
    std::fflush(stdout);
  };
  std::printf("orchard_nav run: %s (%s), ROS_DOMAIN_ID=%d, output in %s%s\n", scenario.name.c_str(),
              runner::toString(scenario.kind).c_str(), options.domain_id, options.out_dir.c_str(),
              keystore.empty() ? "" : (", secured with " + options.keystore).c_str());
  const runner::RunOutcome outcome = runner::runScenario(scenario, options);
  std::printf("\n%s\n", outcome.summary_markdown.c_str());
  for (const auto& line : outcome.check_lines) std::printf("%s\n", line.c_str());
  std::printf("\nreport: %s%s\n", outcome.report_path.c_str(),
              outcome.interrupted ? " (interrupted: partial)" : "");
  return outcome.all_checks_passed ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::atomic<bool> stop{false};
  ros::SignalWatcher signals([&stop](int) { stop = true; });

  CLI::App app{"orchard_nav: local planning and track control for orchard rows"};
  app.require_subcommand(1);
  runner::WaypointTrialConfig config;
  std::string pattern = "curved";  // reaches the goal in ~21 s of sim time at 1.0 m spacing
  std::string out = "out/demo";
  CLI::App* demo = app.add_subcommand("demo", "one waypoint-following trial over DDS");
  demo->add_option("--pattern", pattern, "straight, curved or zigzag")
      ->check(CLI::IsMember({"straight", "curved", "zigzag"}));
  demo->add_option("--spacing", config.spacing, "waypoint spacing [m]")
      ->check(CLI::Range(0.1, 10.0));
  demo->add_option("--controller", config.controller_mode, "track controller mode")
      ->check(CLI::IsMember({"clipped_p2p", "unclipped_p2p", "pure_pursuit"}));
  demo->add_option("--rtf", config.real_time_factor, "simulation speed-up")
      ->check(CLI::Range(0.1, 20.0));
  demo->add_option("--out", out, "folder for the nodes' logs");
  std::string scenario_file;
  std::string run_out = "out/run";
  int trials = 0;
  CLI::App* run = app.add_subcommand("run", "run a scenario's trials and write its report");
  run->add_option("scenario", scenario_file, "scenario YAML (params/scenarios/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("--trials", trials, "number of trials (replaces the scenario's)")
      ->check(CLI::Range(1, 1000));
  run->add_option("--out", run_out, "report folder");
  std::string keystore;
  run->add_option("--keystore", keystore,
                  "SROS2 keystore: every node secured (Enforce) in its enclave /orchard_nav/<node>")
      ->check(CLI::ExistingDirectory);
  bool check_only = false;
  run->add_flag("--check", check_only,
                "load the scenario and check its node parameters against the nodes' schemas, then "
                "exit (0: it would start)");
  CLI11_PARSE(app, argc, argv);

  if (run->parsed() && check_only) {
    try {
      const runner::Scenario scenario = runner::loadScenario(scenario_file);
      checkNodeOverrides(scenario);
      std::printf("%s: %s, %zu variant(s): the scenario and its node parameters are valid\n",
                  scenario_file.c_str(), runner::toString(scenario.kind).c_str(),
                  std::max<std::size_t>(1, scenario.variants.size()));
      return 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "orchard_nav: %s\n", e.what());
      return 1;
    }
  }
  if (run->parsed()) {
    std::string command_line;
    for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);
    try {
      return runScenarioCommand(scenario_file, trials, run_out, keystore, command_line, stop);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "orchard_nav: %s\n", e.what());
      return 1;
    }
  }

  try {
    config.pattern = controller::patternFromString(pattern);
    config.bin_dir = binDir();
    config.params_dir = defaultParamsDir();
    config.domain_id = ros::resolveDomainId(-1);
    const ros::DomainLock domain_lock = claimDomain(config.domain_id);
    fs::create_directories(out);
    config.log_dir = fs::canonical(out).string();
    config.mcap_path = config.log_dir + "/trial.mcap";
    config.stop_requested = &stop;
    return runDemo(config);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orchard_nav: %s\n", e.what());
    return 1;
  }
}
