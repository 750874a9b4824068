#include "orchard_nav/components/track_controller_component.hpp"

#include <fastdds/dds/publisher/Publisher.hpp>

#include <cmath>
#include <stdexcept>

#include "orchard_nav/controller/parameter_schema.hpp"
#include "orchard_nav/controller/plan_waypoints.hpp"
#include "orchard_nav/ros/schema_parameters.hpp"
#include "orchard_nav/ros/time.hpp"
#include "text_format.hpp"
#include "track_controller_conversions.hpp"

namespace orchard_nav::components {
namespace {

namespace conv = track_controller_conversions;
using controller::State;
using std::chrono::milliseconds;
using text_format::fixed;

/// ~/status changes other than of the state or the hold are published at most this often.
constexpr std::chrono::milliseconds kStatusMinPeriod(500);

/// Issues of one mission listed in the log; the rest are counted.
constexpr std::size_t kMaxListedIssues = 20;

std::string sourceName(bool local_plan) { return local_plan ? "/local_plan" : "/waypoints"; }

}  // namespace

struct TrackControllerComponent::Endpoints {
  std::shared_ptr<ros::Publisher<geometry_msgs::msg::Twist>> twist;
  std::shared_ptr<ros::Publisher<geometry_msgs::msg::TwistStamped>> twist_stamped;
  std::shared_ptr<ros::Publisher<std_msgs::msg::String>> status;
  std::shared_ptr<ros::Subscription<nav_msgs::msg::Odometry>> odom;
  std::shared_ptr<ros::Subscription<nav_msgs::msg::Path>> local_plan;
  std::shared_ptr<ros::AnyDurabilitySubscription<geometry_msgs::msg::PoseArray>> waypoints;
  std::shared_ptr<ros::AnyDurabilitySubscription<std_msgs::msg::Float32MultiArray>> waypoint_speeds;
  std::shared_ptr<ros::ServiceServer<ros::TriggerService>> start, stop, reset;
  std::unique_ptr<ros::Timer> timer;
  std::unique_ptr<ros::Timer> watchdog;
};

TrackControllerComponent::TrackControllerComponent(ros::Context& context, ros::NodeOptions options)
    : node_(context, std::move(options)) {
  declareParameters();
  node_.finishParameters();
  controller_.emplace(params_);
  enableLiveTuning();
  createEndpoints();
  node_.logger().info(
      "following " + node_.resolve("local_plan") + " or " + node_.resolve("waypoints") + " + " +
      node_.resolve("waypoint_speeds") + ", publishing " + node_.resolve("cmd_vel") + " at " +
      fixed(params_.control_rate_hz, 1) + " Hz, mode " + controller::toString(params_.mode) +
      (params_.autostart ? ", autostart" : ", waiting for start"));
}

TrackControllerComponent::~TrackControllerComponent() = default;

void TrackControllerComponent::declareParameters() {
  auto& p = node_.parameters();
  ros::declareSchema(p, controller::parameterSchema(), params_);
  ros::declareSchema(p, trackControllerSettingsSchema(), settings_);
  try {
    params_.validate();  // open bounds and cross-field rules of the schema
    trackControllerSettingsSchema().validate(settings_);
  } catch (const parameters::ParameterValueError& e) {
    throw ros::ParameterError(node_.fullyQualifiedName() + ": " + e.what());
  }
}

void TrackControllerComponent::createEndpoints() {
  endpoints_ = std::make_unique<Endpoints>();
  auto& e = *endpoints_;
  if (settings_.publish_stamped) {
    e.twist_stamped =
        node_.createPublisher<geometry_msgs::msg::TwistStamped>("cmd_vel", ros::Qos::defaults(10));
  } else {
    e.twist = node_.createPublisher<geometry_msgs::msg::Twist>("cmd_vel", ros::Qos::defaults(10));
  }
  e.status = node_.createPublisher<std_msgs::msg::String>("~/status", ros::Qos::latched());
  e.odom = node_.createSubscription<nav_msgs::msg::Odometry>(
      "odom", ros::Qos::bestEffortLatest(),
      [this](const std::shared_ptr<const nav_msgs::msg::Odometry>& m) { onOdometry(*m); });
  e.local_plan = node_.createSubscription<nav_msgs::msg::Path>(
      "local_plan", ros::Qos::defaults(1),
      [this](const std::shared_ptr<const nav_msgs::msg::Path>& m) { onLocalPlan(*m); });
  e.waypoints = node_.createAnyDurabilitySubscription<geometry_msgs::msg::PoseArray>(
      "waypoints", ros::kMissionTopicDepth,
      [this](const std::shared_ptr<const geometry_msgs::msg::PoseArray>& m) { onWaypoints(m); });
  e.waypoint_speeds = node_.createAnyDurabilitySubscription<std_msgs::msg::Float32MultiArray>(
      "waypoint_speeds", ros::kMissionTopicDepth,
      [this](const std::shared_ptr<const std_msgs::msg::Float32MultiArray>& m) {
        onWaypointSpeeds(m);
      });
  const auto trigger = [this](Command command) {
    return [this, command](const std_srvs::srv::Trigger_Request&,
                           std_srvs::srv::Trigger_Response& response) {
      const auto result = onService(command);
      response.success(result.success);
      response.message(result.message);
    };
  };
  e.start = node_.createService<ros::TriggerService>("~/start", trigger(Command::kStart));
  e.stop = node_.createService<ros::TriggerService>("~/stop", trigger(Command::kStop));
  e.reset = node_.createService<ros::TriggerService>("~/reset", trigger(Command::kReset));
  const auto period = ros::durationFromSeconds(1.0 / params_.control_rate_hz);
  e.timer = node_.createTimer(period, [this] { onTimer(); });
  e.watchdog =
      node_.createTimer(TrackControllerSettings::kWatchdogPeriod, [this] { onWatchdog(); });
}

double TrackControllerComponent::now() const { return node_.clock().nowSeconds(); }

void TrackControllerComponent::onOdometry(const nav_msgs::msg::Odometry& msg) {
  try {
    pose_ = conv::poseFromOdometry(msg);
  } catch (const std::invalid_argument& e) {
    warnings_.reject("odom", e.what());
    return;
  }
  odom_.received(now());
  applyPendingMission();
}

void TrackControllerComponent::onLocalPlan(const nav_msgs::msg::Path& msg) {
  try {
    auto mission = conv::missionFromPath(msg, settings_.max_waypoints);
    if (settings_.local_plan_mode != controller::Mode::kPurePursuit &&
        settings_.local_plan_aim_distance == 0.0 && settings_.local_plan_spacing > 0.0) {
      // The waypoint being driven to stays one of the next plan's (waypointsAlongArcLength).
      const std::optional<controller::Vec2> keep =
          source_ == Source::kLocalPlan ? controller_->drivenWaypoint() : std::nullopt;
      mission = controller::waypointsAlongArcLength(mission, settings_.local_plan_spacing, keep,
                                                    params_.reach_radius);
    }
    plan_.received(now());
    followMission(mission, Source::kLocalPlan);
  } catch (const std::invalid_argument& e) {
    warnings_.reject("local_plan", e.what());
    return;
  }
  // A new plan is acted on at once rather than at the next tick (up to 1 / rate_hz later): the
  // latency from a LiDAR scan to the command that reacts to it is then perception + planner.
  if (settings_.control_on_plan) onTimer();
}

void TrackControllerComponent::onWaypoints(
    const std::shared_ptr<const geometry_msgs::msg::PoseArray>& msg) {
  try {
    conv::posesFromPoseArray(*msg, settings_.max_waypoints);
  } catch (const std::invalid_argument& e) {
    waypoints_.clearPoses();
    warnings_.reject("waypoints", e.what());
    return;
  }
  waypoints_.setPoses(msg);
  tryFormWaypointMission();
}

void TrackControllerComponent::onWaypointSpeeds(
    const std::shared_ptr<const std_msgs::msg::Float32MultiArray>& msg) {
  try {
    conv::speedsFromArray(*msg, settings_.max_waypoints);
  } catch (const std::invalid_argument& e) {
    waypoints_.clearSpeeds();
    warnings_.reject("waypoint_speeds", e.what());
    return;
  }
  waypoints_.setSpeeds(msg);
  tryFormWaypointMission();
}

void TrackControllerComponent::tryFormWaypointMission() {
  if (waypoints_.mismatched()) {
    warnings_.rejectWaypointPair("waypoints", waypoints_.poseCount(), "waypoint_speeds",
                                 waypoints_.speedCount());
    return;
  }
  const auto pair = waypoints_.take();
  if (!pair) return;
  try {
    followMission(conv::missionFromWaypoints(*pair->poses, *pair->speeds, settings_.max_waypoints),
                  Source::kWaypoints);
  } catch (const std::invalid_argument& e) {
    // Valid halves that do not make a mission together (e.g. duplicate consecutive poses).
    warnings_.reject("waypoints", e.what());
  }
}

void TrackControllerComponent::followMission(const controller::Mission& mission, Source source) {
  if (!pose_) {
    if (!pending_mission_) {
      node_.logger().info("trajectory from " + sourceName(source == Source::kLocalPlan) +
                          " held until the first " + node_.resolve("odom") + " arrives");
    }
    pending_mission_.emplace(mission, source);
    return;
  }
  const bool local = source == Source::kLocalPlan;
  const bool continue_plan = local && source_ == Source::kLocalPlan;
  if (local) {
    controller_->setSteering(settings_.local_plan_mode, settings_.local_plan_lookahead,
                             settings_.local_plan_aim_distance);
  } else {
    controller_->setSteering(params_.mode, params_.lookahead_distance, params_.aim_distance);
  }
  const auto report = continue_plan ? controller_->replaceMission(mission, *pose_, now())
                                    : controller_->setMission(mission, *pose_, now());
  source_ = source;
  pending_mission_.reset();
  last_report_ = report;

  // A local plan arrives every planner cycle: its summary is throttled, a waypoint mission's
  // is logged each time.
  std::string summary =
      "mission from " + sourceName(local) + ": " + std::to_string(controller_->mission().size()) +
      " waypoints, " + fixed(controller_->mission().length()) + " m, " +
      (report.feasible() ? "feasible"
                         : std::to_string(report.issues.size()) + " infeasible waypoint(s)");
  auto& log = node_.logger();
  const auto level = report.feasible() ? ros::LogLevel::kInfo : ros::LogLevel::kWarn;
  if (local && continue_plan) {
    log.logThrottled(level, "plan summary", std::chrono::milliseconds(5000), summary);
  } else {
    log.log(level, summary);
  }
  if (report.feasible() || (local && continue_plan)) return;
  for (std::size_t i = 0; i < report.issues.size() && i < kMaxListedIssues; ++i) {
    const auto& issue = report.issues[i];
    log.warn("  waypoint " + std::to_string(issue.index) + ": " +
             controller::toString(issue.reason) + ": " + issue.message);
  }
  if (report.issues.size() > kMaxListedIssues) {
    log.warn("  ... and " + std::to_string(report.issues.size() - kMaxListedIssues) + " more");
  }
}

void TrackControllerComponent::applyPendingMission() {
  if (!pending_mission_) return;
  auto pending = std::move(*pending_mission_);
  pending_mission_.reset();
  followMission(pending.first, pending.second);
}

controller::ServiceResult TrackControllerComponent::onService(Command command) {
  controller::ServiceResult result;
  std::string name;
  switch (command) {
    case Command::kStart:
      name = "start";
      result = controller_->start();
      break;
    case Command::kStop:
      name = "stop";
      result = controller_->stop();
      break;
    case Command::kReset:
      name = "reset";
      result = controller_->reset();
      source_ = Source::kNone;
      pending_mission_.reset();
      waypoints_.clear();
      break;
  }
  node_.logger().log(
      result.success ? ros::LogLevel::kInfo : ros::LogLevel::kWarn,
      "~/" + name + ": " + (result.success ? "ok" : "refused") + ": " + result.message);
  return result;
}

bool TrackControllerComponent::inputsFresh(double t) const {
  return !odom_.stale(t, settings_.odom_timeout) &&
         (source_ != Source::kLocalPlan || !plan_.stale(t, settings_.plan_timeout));
}

void TrackControllerComponent::onWatchdog() {
  if (!node_.clock().started()) return;
  const double t = now();
  odom_.noteRunning(t);
  plan_.noteRunning(t);
  if (pose_ && last_cycle_fresh_ && !inputsFresh(t)) onTimer();
}

void TrackControllerComponent::onTimer() {
  if (!node_.clock().started()) return;  // sim time before the first /clock
  const double t = now();
  last_cycle_fresh_ = false;
  const auto driving = [this] {
    const State s = controller_->state();
    return s == State::kAlign || s == State::kGoto || s == State::kPause;
  };
  if (!pose_) {
    if (driving() || pending_mission_)
      warnings_.warn("no odom", "no " + node_.resolve("odom") + " yet: holding still");
    publishCommand(0.0, 0.0);
    return;
  }
  if (odom_.stale(t, settings_.odom_timeout)) {
    if (driving()) {
      warnings_.warn("stale odom", node_.resolve("odom") + " is " + fixed(odom_.age(t)) +
                                       " s old (odom_timeout " + fixed(settings_.odom_timeout) +
                                       " s): zero command");
    }
    publishCommand(0.0, 0.0);
    return;
  }
  if (source_ == Source::kLocalPlan && plan_.stale(t, settings_.plan_timeout)) {
    if (driving()) {
      warnings_.warn("stale plan", node_.resolve("local_plan") + " is " + fixed(plan_.age(t)) +
                                       " s old (plan_timeout " + fixed(settings_.plan_timeout) +
                                       " s + " + fixed(plan_.grace()) +
                                       " s for this node's own stall): zero command");
    }
    publishCommand(0.0, 0.0);
    return;
  }
  last_cycle_fresh_ = true;
  controller::Command command;
  try {
    command = controller_->update(*pose_, t);
  } catch (const std::exception& e) {
    node_.logger().error(std::string("controller update failed: ") + e.what());
    publishCommand(0.0, 0.0);
    return;
  }
  publishCommand(command.v, command.omega);
  publishStatus(command.state, command.target_index);

  if (last_state_ != command.state) {
    node_.logger().info("state " + (last_state_ ? controller::toString(*last_state_) : "none") +
                        " -> " + controller::toString(command.state) +
                        (controller_->hasMission()
                             ? " (target " + std::to_string(command.target_index) + " of " +
                                   std::to_string(controller_->mission().size()) + ")"
                             : ""));
    last_state_ = command.state;
  }
  const auto wall = std::chrono::steady_clock::now();
  if (settings_.status_period > 0.0 &&
      wall - last_status_ >= std::chrono::duration<double>(settings_.status_period)) {
    last_status_ = wall;
    std::string line = "status: " + controller::toString(command.state);
    if (controller_->hasMission()) {
      line += ", target " + std::to_string(command.target_index) + "/" +
              std::to_string(controller_->mission().size()) + " at " +
              fixed(command.distance_to_target) + " m, heading error " +
              fixed(command.heading_error) + " rad, from " +
              sourceName(source_ == Source::kLocalPlan);
    }
    line += ", v " + fixed(command.v) + " m/s, omega " + fixed(command.omega) + " rad/s" +
            (controller_->isHeld() ? ", held (call ~/start)" : "");
    node_.logger().info(line);
  }
}

void TrackControllerComponent::publishStatus(controller::State state, std::size_t target) {
  conv::ControllerStatus status;
  status.state = state;
  status.held = controller_->isHeld();
  if (controller_->hasMission()) {
    status.target = target;
    status.waypoints = controller_->mission().size();
    status.report = last_report_;
    status.source = sourceName(source_ == Source::kLocalPlan);
  }
  std::string json = conv::statusJson(status);
  if (json == last_status_json_) return;
  const auto wall = std::chrono::steady_clock::now();
  const std::pair<controller::State, bool> key{state, status.held};
  if (last_published_state_ == key && wall - last_status_publish_ < kStatusMinPeriod) return;
  std_msgs::msg::String message;
  message.data(json);
  endpoints_->status->publish(message);
  last_status_json_ = std::move(json);
  last_published_state_ = key;
  last_status_publish_ = wall;
}

void TrackControllerComponent::publishCommand(double v, double omega) {
  const auto twist = conv::twistFromCommand(v, omega);
  if (endpoints_->twist) {
    endpoints_->twist->publish(twist);
    return;
  }
  geometry_msgs::msg::TwistStamped stamped;
  stamped.header().stamp(ros::timeFromNanoseconds(node_.clock().nowNs()));
  stamped.header().frame_id(settings_.robot_base_frame);
  stamped.twist(twist);
  endpoints_->twist_stamped->publish(stamped);
}

void TrackControllerComponent::onShutdown() {
  if (!endpoints_) return;
  publishCommand(0.0, 0.0);
  // The process may end right after: let reliable subscribers acknowledge the zero command.
  constexpr std::chrono::milliseconds kAckTimeout(500);
  if (endpoints_->twist) {
    endpoints_->twist->waitForAcknowledgments(kAckTimeout);
  } else {
    endpoints_->twist_stamped->waitForAcknowledgments(kAckTimeout);
  }
  node_.logger().info("shutdown: zero command published on " + node_.resolve("cmd_vel"));
}

}  // namespace orchard_nav::components
