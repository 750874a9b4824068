// One trial over DDS, the way the robot runs: a configurable set of nodes (sim, perception,
// planner, track_controller) started as separate processes with parameter overrides and
// per-node logs, the mission published by the runner (latched /plan, or /waypoints +
// /waypoint_speeds), every topic recorded to one MCAP file, the true trajectory taken from
// /sim/ground_truth. The trial ends at the goal, on a timeout, on a collision (/sim/collision),
// when a node exits, or when stop is requested (Ctrl-C). Children are stopped (SIGTERM, then
// SIGKILL) on every path out, exceptions included.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "orchard_nav/evaluation/trajectory.hpp"
#include "orchard_nav/geometry/pose2d.hpp"

namespace orchard_nav::runner {

/// A node process: `bin_dir/executable --ros-args --params-file params_file -p k:=v ...`.
struct NodeLaunch {
  std::string name;         ///< log file stem, e.g. "planner" (→ planner.log)
  std::string executable;   ///< file name in bin_dir, e.g. "orchard_nav_planner"
  std::string params_file;  ///< empty: none
  /// `-p key:=value` overrides, in order (later ones win, as with ros2 run).
  std::vector<std::pair<std::string, std::string>> parameters;
};

/// What the runner publishes, latched (reliable, transient local), before waiting for the goal.
struct TrialMission {
  enum class Kind {
    kPlan,       ///< nav_msgs/Path on /plan (frame odom), the planner's task path
    kWaypoints,  ///< geometry_msgs/PoseArray /waypoints + Float32MultiArray /waypoint_speeds
  };
  Kind kind = Kind::kPlan;
  std::vector<Pose2D> poses;   ///< at least one; the last is the goal
  std::vector<double> speeds;  ///< kWaypoints: one per pose [m/s]; ignored for kPlan
};

/// A point of an obstacle cloud the runner publishes itself (frame odom) when no perception
/// node runs: the "oracle" stand-in for perception, see TrialConfig::oracle_obstacles.
struct CloudPoint {
  float x = 0.0F;
  float y = 0.0F;
  float z = 0.0F;
};

struct TrialConfig {
  std::string bin_dir;            ///< where the node executables are
  std::vector<NodeLaunch> nodes;  ///< started in this order, stopped in reverse
  std::string log_dir;            ///< node logs; empty: /dev/null
  std::string mcap_path;          ///< recording of every topic; empty: none
  int lidar_record_every = 1;     ///< record every n-th /ouster/points cloud, >= 1
  int domain_id = 0;
  TrialMission mission;
  /// Goal reached: within goal_tolerance [m] of the last mission pose and |v| < 0.05 m/s for
  /// goal_settle_time [s] of sim time.
  double goal_tolerance = 0.2;
  double goal_settle_time = 1.0;
  double timeout = 120.0;  ///< sim seconds after the first ground-truth sample
  /// Wall seconds to wait for the first ground-truth sample before giving up.
  double startup_timeout = 30.0;
  /// When non-empty, published as /obstacle_points (sensor_msgs/PointCloud2, xyz float32,
  /// frame odom) at 10 Hz of sim time; empty when a perception node provides the cloud.
  std::vector<CloudPoint> oracle_obstacles;
  /// Set from another thread (Ctrl-C) to end the trial early; may be null.
  const std::atomic<bool>* stop_requested = nullptr;
  /// An SROS2 keystore (docs/security.md); empty: no DDS-Security. With one, every node starts
  /// in Enforce mode in its enclave enclaveOf(launch), and this process's participant uses
  /// kRunnerEnclave.
  /// @pre this process's environment has ROS_SECURITY_ENABLE=true, ROS_SECURITY_STRATEGY=Enforce
  /// and ROS_SECURITY_KEYSTORE=keystore (runTrial throws otherwise).
  std::string keystore;
};

/// The enclave of the runner's own participant (params/security/policy.xml).
inline constexpr const char* kRunnerEnclave = "/orchard_nav/runner";
/// A node's enclave with a keystore: /orchard_nav/<name> (sim, perception, planner, ...).
std::string enclaveOf(const NodeLaunch& launch);

struct TrialResult {
  bool reached_goal = false;
  bool collided = false;
  /// "goal reached", "collision", "timeout", "interrupted" or "<node> exited (code c)".
  std::string end_reason;
  double duration = 0.0;              ///< sim seconds from the first ground-truth sample
  evaluation::Trajectory trajectory;  ///< true pose and body twist at the sim's rate
  std::uint64_t recorded_messages = 0;
};

/// One status line about once per sim second ("t=  12.0 s  x= 7.20 y= 0.85 ...").
using ProgressCallback = std::function<void(const std::string&)>;

/// Runs the trial. @throws std::runtime_error if a node cannot be started or the recording
/// cannot be written; std::invalid_argument for an empty mission or node list.
TrialResult runTrial(const TrialConfig& config, const ProgressCallback& progress);

}  // namespace orchard_nav::runner
