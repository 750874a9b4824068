// The track_controller node (docs/design.md sections 2 and 5): a thin shell around
// controller::TrackController. It converts and validates messages, decides which trajectory
// to follow, runs the controller on a timer of the node clock and publishes /cmd_vel. It holds
// no algorithm.
//
// Topics (relative names, so `-r __ns:=/robot1` moves them; at the root they are these):
// clang-format off
//   /odom             nav_msgs/Odometry            sub, best effort keep last 1 (any publisher)
//   /local_plan       nav_msgs/Path                sub, reliable keep last 1; stamps: planned times
//   /waypoints        geometry_msgs/PoseArray      sub, reliable transient local depth 1
//   /waypoint_speeds  std_msgs/Float32MultiArray   sub, reliable transient local depth 1
//   /cmd_vel          geometry_msgs/Twist          pub, reliable keep last 10 (TwistStamped if
//                                                  publish_stamped), every 1 / rate_hz and on
//                                                  each new /local_plan (control_on_plan)
//   ~/status          std_msgs/String              pub, reliable transient local depth 1; JSON:
//                                                  state, target, held, feasibility (see
//                                                  track_controller_conversions.hpp), at once on
//                                                  a change of state or hold, else at most 2 Hz
// clang-format on
// Services: ~/start, ~/stop, ~/reset (std_srvs/Trigger), i.e. /track_controller/start, ….
//
// Steering: /waypoints missions with `mode` (the clipped P2P law of "Curvature-Constrained Motion
// Planning Method for Differential-Drive Mobile Robot Platforms" by default), /local_plan with
// `local_plan_mode` (Pure Pursuit, L = local_plan_lookahead, by default).
//
// Input rule: the trajectory that arrived last is followed. A /waypoints mission is formed when
// a PoseArray and a speeds array of the same length have both arrived (the newest of each; a
// pair is used once, so a new mission needs both messages again). A /local_plan replaces a
// followed /local_plan from the first waypoint ahead (TrackController::replaceMission); any
// other switch starts the new trajectory from its first waypoint.
//
// Safety: no command moves the robot unless the odometry is younger than odom_timeout and,
// while a /local_plan is followed, the plan is younger than plan_timeout (ages are taken at
// reception on the node clock, so clock offsets between hosts do not matter). Between control
// ticks a watchdog checks those ages every kWatchdogPeriod, so an input that goes stale stops
// the robot within its timeout + kWatchdogPeriod rather than + 1 / rate_hz (docs/reliability.md:
// the fail-safe times); a grace of at most one stream period is added for the time this node
// itself was stalled since the last sample (input_freshness.hpp). Every wire input is validated; a
// bad one is counted, warned about (throttled) and ignored. onShutdown() publishes a zero Twist.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "orchard_nav/components/input_freshness.hpp"
#include "orchard_nav/components/throttled_warnings.hpp"
#include "orchard_nav/components/waypoint_pairing.hpp"
#include "orchard_nav/controller/track_controller.hpp"
#include "orchard_nav/parameters/schema.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav::components {

/// The node's own settings (the controller's are controller::Parameters).
struct TrackControllerSettings {
  double odom_timeout = 0.2;  ///< [s] odometry older than this → zero Twist, range (0, 60]
  double plan_timeout = 0.2;  ///< [s] followed /local_plan older than this → zero Twist, (0, 60]
  /// How often the watchdog checks the input ages between control ticks (not a parameter: it
  /// only bounds the detection delay, and costs two comparisons).
  static constexpr std::chrono::milliseconds kWatchdogPeriod{20};
  bool publish_stamped = false;  ///< publish TwistStamped instead of Twist on /cmd_vel
  std::string robot_base_frame = "base_link";  ///< TwistStamped header.frame_id
  std::size_t max_waypoints = 10000;  ///< larger PoseArray / Path / speed arrays are rejected
  double status_period = 5.0;         ///< [s] period of the status log line, 0 disables, [0, 3600]
  /// Steering law for /local_plan (`mode` applies to /waypoints missions). Pure Pursuit by
  /// default: the paper's P2P law aims at the next plan point, 0.1-0.25 m ahead on a dense plan,
  /// where it commands about half the plan's curvature (docs/scenarios.md).
  controller::Mode local_plan_mode = controller::Mode::kPurePursuit;
  double local_plan_lookahead = 0.8;  ///< [m] Pure Pursuit L for /local_plan, (0, 100]
  /// [m] P2P modes on /local_plan: the law aims at the plan's point this far ahead of the robot
  /// (controller::Parameters::aim_distance); 0 drives to waypoints taken from the plan
  /// (local_plan_spacing). 0 or [0.05, 100].
  double local_plan_aim_distance = 0.4;
  /// [m] P2P modes on /local_plan with local_plan_aim_distance 0: the plan is thinned to
  /// waypoints this far apart along its arc length (controller::waypointsAlongArcLength, the
  /// paper's rule n = max(ceil(l / s) - 1, 0)); 0 drives the dense plan's poses as waypoints.
  /// 0 or [0.05, 100].
  double local_plan_spacing = 0.5;
  /// Also run a control cycle when a /local_plan arrives (so /cmd_vel reacts to a new plan at
  /// once, not up to 1 / rate_hz later); /cmd_vel then comes at rate_hz plus the plan rate.
  bool control_on_plan = true;
};

/// The node's own parameters, declared after controller::parameterSchema()'s.
const parameters::Schema<TrackControllerSettings>& trackControllerSettingsSchema();

class TrackControllerComponent {
 public:
  /// Declares every parameter, validates them (controller::Parameters::validate), then creates
  /// the endpoints and the control timer.
  /// @throws ros::ParameterError naming the parameter for a bad value or unknown key.
  TrackControllerComponent(ros::Context& context, ros::NodeOptions options);
  ~TrackControllerComponent();

  /// Publishes a zero Twist and waits (bounded) until the subscribers acknowledged it.
  void onShutdown();

  ros::Node& node() { return node_; }

 private:
  enum class Source { kNone, kWaypoints, kLocalPlan };
  /// The three std_srvs/Trigger services, each bound to its own command when it is created.
  enum class Command { kStart, kStop, kReset };
  struct Endpoints;  // publishers, subscriptions, services, timer

  void declareParameters();
  /// Marks the tunable parameters dynamic and applies accepted set_parameters requests
  /// (track_controller_live_tuning.cpp).
  void enableLiveTuning();
  std::string applyParameterChanges(const ros::ParameterChanges& changes);
  void createEndpoints();

  void onOdometry(const nav_msgs::msg::Odometry& msg);
  void onLocalPlan(const nav_msgs::msg::Path& msg);
  void onWaypoints(const std::shared_ptr<const geometry_msgs::msg::PoseArray>& msg);
  void onWaypointSpeeds(const std::shared_ptr<const std_msgs::msg::Float32MultiArray>& msg);
  void tryFormWaypointMission();
  void followMission(const controller::Mission& mission, Source source);
  void applyPendingMission();
  void onTimer();
  /// Runs a control cycle (which publishes the zero Twist) when an input went stale since the
  /// last cycle.
  void onWatchdog();
  /// Whether odometry and a followed /local_plan are younger than their timeouts at `t`.
  bool inputsFresh(double t) const;
  controller::ServiceResult onService(Command command);

  void publishCommand(double v, double omega);
  /// Publishes ~/status if it changed: at once when the state or the hold changed, else at
  /// most every kStatusMinPeriod.
  void publishStatus(controller::State state, std::size_t target);
  double now() const;

  ros::Node node_;
  ThrottledWarnings warnings_{node_};  ///< throttled warnings, refused inputs counted per topic
  controller::Parameters params_;
  TrackControllerSettings settings_;
  std::optional<controller::TrackController> controller_;
  std::unique_ptr<Endpoints> endpoints_;

  std::optional<Pose2D> pose_;  ///< latest valid odometry
  /// Receipts of valid odometry and /local_plan on the node clock: lost after their timeout.
  InputFreshness odom_{
      std::chrono::duration<double>(TrackControllerSettings::kWatchdogPeriod).count()};
  InputFreshness plan_{
      std::chrono::duration<double>(TrackControllerSettings::kWatchdogPeriod).count()};
  bool last_cycle_fresh_ = false;  ///< the inputs were fresh at the latest control cycle
  Source source_ = Source::kNone;
  /// A trajectory that arrived before the first odometry (needs a pose to be set).
  std::optional<std::pair<controller::Mission, Source>> pending_mission_;
  WaypointPairing waypoints_;  ///< /waypoints + /waypoint_speeds, paired
  std::optional<controller::State> last_state_;
  std::chrono::steady_clock::time_point last_status_{};
  controller::FeasibilityReport last_report_;  ///< of the latest mission
  std::string last_status_json_;
  std::optional<std::pair<controller::State, bool>> last_published_state_;
  std::chrono::steady_clock::time_point last_status_publish_{};
};

}  // namespace orchard_nav::components
