// A scenario file (params/scenarios/*.yaml; docs/scenarios.md documents every key): which
// experiment, how many trials with which seeds, the world, the mission, the nodes' parameter
// overrides, and the thresholds the report checks. Loading is strict: an unknown key, a wrong
// type or an out-of-range value throws std::invalid_argument whose message starts with the
// file name and names the key path, e.g. "s.yaml: task.speed: expected a number, got 'fast'".
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "orchard_nav/sim/world_description.hpp"

namespace orchard_nav::runner {

enum class ScenarioKind { kOrchardAvoidance, kWaypointPatterns };

/// Where the planner's /obstacle_points come from.
enum class ObstacleSource {
  kPerception,  ///< the orchard_nav_perception node (LiDAR → obstacle cloud), as on the robot
  kOracle,      ///< the runner publishes points on the world's trunks and obstacles (no LiDAR)
  kAuto,        ///< kPerception when its executable exists next to orchard_nav, else kOracle
};

/// Straight task path of orchard_avoidance: from `start` along +x over `length`.
struct TaskPath {
  double start_x = 0.0;  ///< [m]
  double start_y = 0.0;  ///< [m]; the alley centre line of the default world is y = 0
  double length = 20.0;  ///< [m], > 0
  double speed = 0.6;    ///< nominal speed [m/s] (Smooth-Planner), > 0
  double spacing = 0.5;  ///< pose spacing of /plan [m], > 0
};

/// The controller experiment: every pattern × spacing × controller, `trials` runs each.
/// The conditions under which the whole pattern matrix runs once (waypoint_patterns'
/// `patterns.conditions`); the report headlines the first.
struct PatternCondition {
  std::string name = "default";  ///< a label for tables and folders: [A-Za-z0-9_-]+
  /// The sim's localisation_profile (gnss, rtk); "" keeps the scenario's sim section.
  std::string localisation_profile;
  /// The track_controller's min_turning_radius R_min [m] (κmax = 1/R_min); 0 keeps its own.
  double min_turning_radius = 0.0;
};

struct PatternMatrix {
  /// One unnamed condition by default: the nodes' own parameters.
  std::vector<PatternCondition> conditions{PatternCondition{}};
  std::vector<std::string> patterns{"straight", "curved", "zigzag"};
  std::vector<double> spacings{2.0, 1.0, 0.5};
  std::vector<std::string> controllers{"clipped_p2p", "unclipped_p2p", "pure_pursuit"};
  double speed = 0.6;  ///< waypoint speed [m/s], > 0
};

/// Thresholds of the done criteria, checked in the report.
struct ScenarioChecks {
  double min_safety_margin = 0.9;  ///< paper margin 2.25 − max|e| must be >= this [m]
  double return_tolerance = 0.1;   ///< max|e| after the manoeuvre must be <= this [m]
  double kappa_max = 10.0;         ///< clipped_p2p must not exceed this κ [rad/m]
};

/// `nodes.<name>.<parameter>: value` overrides per node, in file order, as ROS argument strings.
using NodeOverrides = std::map<std::string, std::vector<std::pair<std::string, std::string>>>;

/// One configuration of an orchard_avoidance scenario (`variants:`, docs/scenarios.md): every
/// trial runs once per variant, with the variant's overrides applied after the scenario's.
struct ScenarioVariant {
  std::string name;  ///< [a-z0-9_]+, unique; names the trial folders and the report's sections
  NodeOverrides node_parameters;
  /// Whether the report's done criteria apply to it (an ablation row may be expected to fail).
  bool checked = true;
};

struct Scenario {
  std::string file;  ///< the path it was loaded from (messages, report)
  std::string name;  ///< `name:`, default the file's stem
  ScenarioKind kind = ScenarioKind::kOrchardAvoidance;
  int trials = 1;                   ///< per pattern combination for waypoint_patterns, >= 1
  std::vector<std::int64_t> seeds;  ///< noise seed of trial k is seeds[k]; size >= trials
  std::int64_t world_seed = 1;      ///< same orchard in every trial ("identical conditions")
  double real_time_factor = 2.0;    ///< sim speed-up, (0, 100]
  double timeout = 120.0;           ///< sim seconds per trial, > 0
  double startup_timeout = 30.0;    ///< wall seconds until the sim's first sample, > 0
  double goal_tolerance = 0.3;      ///< [m], > 0
  double robot_length = 1.0;        ///< footprint L [m] → sim vehicle, planner, evaluation
  double robot_width = 0.75;        ///< footprint W [m]
  ObstacleSource obstacle_source = ObstacleSource::kAuto;
  TaskPath task;         ///< orchard_avoidance only
  PatternMatrix matrix;  ///< waypoint_patterns only
  ScenarioChecks checks;
  /// Half the row spacing unless given (evaluation.row_half_width) [m].
  double row_half_width = 2.25;
  double deviation_threshold = 0.05;  ///< avoidance start/end threshold [m]
  double merge_gap = 1.0;             ///< [s], see evaluation::AvoidanceParameters
  /// The inline `world:` and `sim:` sections, validated, written to each trial's world file.
  YAML::Node world_yaml;
  YAML::Node sim_yaml;
  sim::WorldDescription world;
  /// Every how many /ouster/points clouds one is recorded (`recording.lidar_every`, >= 1; 1 keeps
  /// all). A 64 x 1024 scan is 3 MB, 1.2 GB per 40 s trial at 10 Hz; the scenarios keep 1 Hz.
  int lidar_record_every = 1;
  /// `nodes.<name>.<parameter>: value` overrides, in file order, as ROS argument strings.
  NodeOverrides node_parameters;
  /// orchard_avoidance only; empty: the trials run once, with node_parameters alone.
  std::vector<ScenarioVariant> variants;
};

/// "orchard_avoidance" / "waypoint_patterns".
std::string toString(ScenarioKind kind);

/// The noise seed of trial `trial` (0-based): seeds[trial], or counting on from the last one.
/// @throws std::invalid_argument if the scenario has no seeds (loadScenario always gives some).
std::int64_t trialSeed(const Scenario& scenario, int trial);

/// Parses and validates a scenario. @throws std::invalid_argument as described above.
Scenario loadScenario(const std::string& path);
/// The same from YAML text; `file` is used in messages.
Scenario parseScenario(const std::string& yaml_text, const std::string& file);

}  // namespace orchard_nav::runner
