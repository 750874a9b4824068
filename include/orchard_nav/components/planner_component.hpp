// The planner node (docs/design.md sections 2 and 4): a thin shell around planner::LocalPlanner. It
// converts and validates messages, runs one planning cycle at rate_hz on the node clock and
// after each new obstacle cloud, and publishes the result. It holds no algorithm.
//
// Topics (relative names, so `-r __ns:=/robot1` moves them; at the root they are these):
// clang-format off
//   /odom             nav_msgs/Odometry            sub, best effort keep last 5 (any publisher)
//   /obstacle_points  sensor_msgs/PointCloud2      sub, best effort keep last 1; xyz float32, odom
//   /plan             nav_msgs/Path                sub, reliable transient local depth 1
//   /waypoints        geometry_msgs/PoseArray      sub, reliable transient local depth 1
//   /waypoint_speeds  std_msgs/Float32MultiArray   sub, reliable transient local depth 1
//   /local_plan       nav_msgs/Path                pub, reliable keep last 1; stamps: planned times
//   /guide_path       nav_msgs/Path                pub, reliable keep last 1 (A* guiding path tau)
// clang-format on
//
// Task path: the input that arrived last, /plan or a /waypoints + /waypoint_speeds pair of equal
// length (the newest of each; a pair is used once). The planner takes the horizon ahead of the
// robot from it. A one-pose task path is planned from the robot's position to that pose.
//
// Safety: ages are taken at reception on the node clock (sim time with use_sim_time), so clock
// offsets between hosts do not matter.
//   - odometry missing or older than odom_timeout: nothing is published (the track controller
//     stops on its own plan_timeout); throttled warning.
//   - obstacle cloud missing or older than cloud_timeout (+ a grace of at most one cloud period
//     for the time this node itself was stalled, input_freshness.hpp): a plan that holds the
//     robot where it is (zero speed) is published, with the reason logged: a robot that has
//     lost its view of the obstacles stops at once rather than braking blind along its heading.
//     A watchdog checks the cloud's age every kWatchdogPeriod between planning cycles, so the
//     stop goes out within cloud_timeout + kWatchdogPeriod of the last cloud while the node
//     runs normally (docs/reliability.md), and the
//     first fresh cloud resumes planning by itself.
//   - every other fallback of the planner (blocked, start in collision, unresolved collision,
//     invalid input) is published as the planner's stopping trajectory and logged with its
//     reason, throttled per reason.
// Every wire input is validated; a bad one is counted, warned about (throttled) and ignored.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "orchard_nav/components/input_freshness.hpp"
#include "orchard_nav/components/throttled_warnings.hpp"
#include "orchard_nav/components/waypoint_pairing.hpp"
#include "orchard_nav/parameters/schema.hpp"
#include "orchard_nav/planner/local_planner.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav::components {

/// The node's own settings (the planner's are planner::Parameters, declared 1:1).
struct PlannerNodeSettings {
  double rate_hz = 10.0;        ///< [Hz] planning and publishing rate, range (0, 100]
  double odom_timeout = 0.5;    ///< [s] older odometry → no plan is published, range (0, 60]
  double cloud_timeout = 0.25;  ///< [s] older obstacle cloud → holding plan, range (0, 60]
  /// How often the watchdog checks the cloud's age between planning cycles (not a parameter:
  /// it only bounds the detection delay).
  static constexpr std::chrono::milliseconds kWatchdogPeriod{20};
  std::size_t max_cloud_points = 200000;  ///< larger clouds are rejected before decoding
  std::size_t max_path_poses = 10000;     ///< longer /plan or /waypoints are rejected
};

/// The node's own parameters, declared after planner::parameterSchema()'s.
const parameters::Schema<PlannerNodeSettings>& plannerSettingsSchema();

class PlannerComponent {
 public:
  /// Declares every parameter, validates them (planner::Parameters::validate), then creates the
  /// endpoints and the planning timer.
  /// @throws ros::ParameterError naming the parameter for a bad value or unknown key.
  PlannerComponent(ros::Context& context, ros::NodeOptions options);
  ~PlannerComponent();

  /// Nothing to do: the track controller stops on a missing plan by itself.
  void onShutdown();

  ros::Node& node() { return node_; }

  /// Inputs rejected so far, per topic (for tests and the status line).
  std::uint64_t rejectedCount(const std::string& topic) const;

 private:
  struct Endpoints;  // publishers, subscriptions, timer

  void declareParameters();
  /// Marks the tunable parameters dynamic and applies accepted set_parameters requests
  /// (planner_live_tuning.cpp).
  void enableLiveTuning();
  std::string applyParameterChanges(const ros::ParameterChanges& changes);
  void createEndpoints();

  void onOdometry(const nav_msgs::msg::Odometry& msg);
  void onCloud(const sensor_msgs::msg::PointCloud2& msg);
  void onPlan(const nav_msgs::msg::Path& msg);
  void tryFormWaypointPath();
  void setTaskPath(std::vector<Eigen::Vector2d> points, std::vector<double> speeds,
                   const std::string& source);

  /// One cycle: checks the inputs' ages, plans or falls back to a stop, publishes.
  void planCycle();
  /// Runs a cycle (which publishes the holding plan) when the cloud went stale since the latest
  /// cycle.
  void onWatchdog();
  void publishStop(double now, const std::string& key, const std::string& reason);
  void publish(const std::vector<planner::TrajectorySample>& samples,
               const std::vector<Eigen::Vector2d>& guide, double now);

  double now() const;

  ros::Node node_;
  ThrottledWarnings warnings_{node_};  ///< throttled warnings, refused inputs counted per topic
  planner::Parameters params_;
  PlannerNodeSettings settings_;
  std::optional<planner::LocalPlanner> planner_;
  std::unique_ptr<Endpoints> endpoints_;

  /// The request of the next cycle: the task path and the cloud are kept in it so that a cycle
  /// copies neither; pose, speed and time are set each cycle.
  planner::PlanningRequest request_;
  std::vector<Eigen::Vector2d> task_points_;  ///< the task path as received
  std::vector<double> task_speeds_;
  bool has_task_ = false;
  std::optional<double> odom_received_;  ///< node-clock time of the latest valid odometry [s]
  /// Receipts of valid clouds on the node clock: lost after cloud_timeout (+ grace).
  InputFreshness cloud_{
      std::chrono::duration<double>(PlannerNodeSettings::kWatchdogPeriod).count()};
  std::optional<double> last_cycle_;        ///< node-clock time of the latest planning cycle [s]
  std::optional<double> last_cloud_cycle_;  ///< ... of the latest cycle a cloud triggered [s]
  /// The latest fused cloud and its sensor origin: a planner rebuilt by a live parameter change
  /// starts its map from them instead of planning blind until the next cloud.
  std::vector<Eigen::Vector3f> last_cloud_;
  Eigen::Vector3d last_sensor_origin_ = Eigen::Vector3d::Zero();
  double robot_speed_ = 0.0;
  Pose2D robot_pose_;
  WaypointPairing waypoints_;                   ///< /waypoints + /waypoint_speeds, paired
  std::map<std::string, std::uint64_t> stops_;  ///< stopping plans published per cause
  std::uint64_t cycles_ = 0;
  std::optional<planner::PlanStatus> last_status_;
};

}  // namespace orchard_nav::components
