#include "orchard_nav/runner/waypoint_trial.hpp"

#include <string>

#include "orchard_nav/runner/trial.hpp"

namespace orchard_nav::runner {

WaypointTrialResult runWaypointTrial(const WaypointTrialConfig& config,
                                     const std::function<void(const std::string&)>& progress) {
  const controller::Mission mission =
      controller::makePattern(config.pattern, config.spacing, config.speed);
  WaypointTrialResult result;
  TrialConfig trial;
  trial.bin_dir = config.bin_dir;
  trial.log_dir = config.log_dir;
  trial.mcap_path = config.mcap_path;
  trial.domain_id = config.domain_id;
  trial.timeout = config.timeout;
  trial.stop_requested = config.stop_requested;
  trial.mission.kind = TrialMission::Kind::kWaypoints;
  for (const auto& w : mission.waypoints()) {
    trial.mission.poses.push_back(w.pose);
    trial.mission.speeds.push_back(w.speed);
    result.waypoints.push_back({w.pose.x, w.pose.y});
  }
  const std::string world =
      config.world_file.empty() ? config.params_dir + "/worlds/open_field.yaml" : config.world_file;
  // No LiDAR: the controller drives the waypoints directly, as in the paper (no planner).
  trial.nodes = {
      {"sim",
       "orchard_nav_sim",
       config.params_dir + "/sim.yaml",
       {{"world_file", world},
        {"lidar_enabled", "false"},
        {"real_time_factor", std::to_string(config.real_time_factor)}}},
      {"track_controller",
       "orchard_nav_track_controller",
       config.params_dir + "/track_controller.yaml",
       {{"use_sim_time", "true"}, {"mode", config.controller_mode}}},
  };
  TrialResult run = runTrial(trial, progress);
  result.reached_goal = run.reached_goal;
  result.collided = run.collided;
  result.end_reason = run.end_reason;
  result.duration = run.duration;
  result.trajectory = std::move(run.trajectory);
  if (result.trajectory.size() >= 3) {
    result.metrics = evaluation::evaluateWaypointTrial(result.trajectory, result.waypoints);
  }
  return result;
}

}  // namespace orchard_nav::runner
