// The whole stack in one thread, without DDS: the sim core (world, tracked vehicle, LiDAR,
// localisation), the perception pipeline, the Smooth-Planner and the track controller, called
// in the order and at the rates the nodes run them. It is the algorithm-level twin of
// `orchard_nav run` (which runs the same libraries as separate processes over Fast DDS):
// deterministic, a few times faster than real time, so the avoidance experiment can be tested
// in CI and debugged with a debugger, and a difference between the two points at the
// middleware (latency, drops), not at the algorithms. Deterministic for a scenario and seed as
// long as the planner's wall-time cap (max_solve_time, 20 ms) does not bind: a replan takes
// p50 0.33 ms, p99 0.52 ms here (bench_planner_replan).
//
// Timing, as the nodes do it (all in sim time):
//   - physics in steps of sim.physics_dt;
//   - each localisation sample goes to the perception pose buffer and becomes the latest odometry;
//   - each LiDAR scan goes through perception at once (its pose at the scan stamp), and its
//     obstacle cloud triggers a planning cycle, as a new /obstacle_points does in the node;
//   - the planner also runs every planner_period from the latest odometry and cloud;
//   - each new plan becomes the controller's mission (missionFromTimedPath + replaceMission, as
//     the track controller node does with /local_plan) and is acted on at once (the node's
//     control_on_plan); the controller also runs every controller_period, and the vehicle
//     holds each command until the next one.
// What it leaves out: transport latency and message loss, and the nodes' staleness timeouts.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "orchard_nav/controller/parameters.hpp"
#include "orchard_nav/evaluation/trajectory.hpp"
#include "orchard_nav/perception/parameters.hpp"
#include "orchard_nav/planner/parameters.hpp"
#include "orchard_nav/sim/simulator.hpp"
#include "orchard_nav/sim/world_description.hpp"

namespace orchard_nav::closed_loop {

struct ClosedLoopConfig {
  sim::WorldDescription world;
  std::uint64_t world_seed = 1;  ///< seed of the world (tree jitter, ground)
  sim::SimulatorParameters sim;  ///< vehicle (footprint), LiDAR, localisation, initial pose
  std::uint64_t seed = 1;        ///< seed of the noise streams
  perception::Parameters perception;
  planner::Parameters planner;
  controller::Parameters controller;
  std::vector<Eigen::Vector2d> task_path;  ///< >= 2 points, in odom (= world)
  /// P2P modes: the plan thinned to waypoints this far apart (track_controller
  /// local_plan_spacing; controller::waypointsAlongArcLength), 0 = every pose [m].
  double local_plan_spacing = 0.5;
  /// A new plan is acted on at once, as the node with control_on_plan (track_controller
  /// control_on_plan); false: at the next controller period only.
  bool control_on_plan = true;
  double planner_period = 0.1;     ///< planner timer period [s], > 0 (node: 1 / rate_hz)
  double controller_period = 0.1;  ///< controller period [s], > 0 (node: 1 / rate_hz)
  double timeout = 60.0;           ///< sim seconds, > 0
  double goal_tolerance = 0.3;     ///< end of the task path within this [m], > 0

  /// @throws std::invalid_argument naming the first invalid field.
  void validate() const;
};

enum class TrialEnd { kGoal, kTimeout, kCollision };
const char* toString(TrialEnd end);

struct ClosedLoopResult {
  TrialEnd end = TrialEnd::kTimeout;
  double end_time = 0.0;                ///< sim time at the end [s]
  evaluation::Trajectory ground_truth;  ///< true pose at every physics step
  /// Planning cycles by status name ("success", "blocked", ...).
  std::map<std::string, int> planner_status_counts;
  /// The reasons of the first few non-success cycles, with their time, for diagnosis.
  std::vector<std::string> planner_failures;
  int perception_failures = 0;  ///< clouds that produced no obstacle points (no pose, ...)
};

/// Called after every controller cycle with the sim time, for progress output.
using ProgressCallback = std::function<void(double sim_time)>;

/// Runs one trial. @throws std::invalid_argument if config.validate() does.
ClosedLoopResult runClosedLoop(const ClosedLoopConfig& config,
                               const ProgressCallback& progress = {});

}  // namespace orchard_nav::closed_loop
