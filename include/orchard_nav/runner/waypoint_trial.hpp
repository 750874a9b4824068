// One waypoint-following trial over DDS, as "Curvature-Constrained Motion Planning Method for
// Differential-Drive Mobile Robot Platforms" runs it: the simulator and the track controller run as
// separate processes, the runner publishes the mission on /waypoints + /waypoint_speeds, records
// the true trajectory from /sim/ground_truth and evaluates it.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "orchard_nav/controller/patterns.hpp"
#include "orchard_nav/evaluation/trajectory.hpp"
#include "orchard_nav/evaluation/waypoint_metrics.hpp"

namespace orchard_nav::runner {

struct WaypointTrialConfig {
  std::string bin_dir;                ///< where orchard_nav_sim and _track_controller are
  std::string params_dir = "params";  ///< sim.yaml and track_controller.yaml
  std::string world_file;             ///< the sim's world; empty: params_dir/worlds/open_field.yaml
  std::string log_dir;                ///< children's logs; empty: discard into /dev/null
  std::string mcap_path;              ///< recording of every topic; empty: none
  int domain_id = 0;
  controller::Pattern pattern = controller::Pattern::kCurved;
  double spacing = 1.0;  ///< waypoint spacing [m]
  double speed = 0.6;    ///< nominal speed [m/s]
  std::string controller_mode = "clipped_p2p";
  double real_time_factor = 4.0;  ///< sim speed-up through /clock
  double timeout = 120.0;         ///< sim seconds before the trial is abandoned
  /// Set from another thread (Ctrl-C) to end the trial early; may be null.
  const std::atomic<bool>* stop_requested = nullptr;
};

struct WaypointTrialResult {
  bool reached_goal = false;
  bool collided = false;
  std::string end_reason;
  double duration = 0.0;              ///< sim seconds
  evaluation::Trajectory trajectory;  ///< true pose at the sim's ground-truth rate
  std::vector<evaluation::Point2> waypoints;
  evaluation::WaypointTrialEvaluation metrics;
};

/// Runs the trial; `progress` receives a one-line status about once per sim second.
/// @throws std::runtime_error if a node cannot be started or exits early.
WaypointTrialResult runWaypointTrial(const WaypointTrialConfig& config,
                                     const std::function<void(const std::string&)>& progress);

}  // namespace orchard_nav::runner
