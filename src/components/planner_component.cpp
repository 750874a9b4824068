#include "orchard_nav/components/planner_component.hpp"

#include <cmath>
#include <stdexcept>

#include "orchard_nav/planner/parameter_schema.hpp"
#include "orchard_nav/planner/trajectory_output.hpp"
#include "orchard_nav/ros/schema_parameters.hpp"
#include "orchard_nav/ros/time.hpp"
#include "planner_conversions.hpp"
#include "text_format.hpp"

namespace orchard_nav::components {
namespace {

namespace conv = planner_conversions;
using planner::PlanStatus;
using std::chrono::milliseconds;
using text_format::fixed;

constexpr milliseconds kStatusPeriod{10000};
/// A cloud triggers a cycle unless the previous cloud-triggered one is more recent than this
/// many periods, and the timer's cycle is skipped when any cycle is (so the two together stay
/// below 2 x rate_hz). A new cloud is planned on at once even right after a timer cycle: with
/// the LiDAR and the timer at the same rate (phase-locked on sim time) it would otherwise wait a
/// whole period for the next timer cycle (measured: /obstacle_points -> /local_plan p50 92 ms,
/// docs/reliability.md).
constexpr double kMinCycleFraction = 0.5;

}  // namespace

struct PlannerComponent::Endpoints {
  std::shared_ptr<ros::Publisher<nav_msgs::msg::Path>> local_plan;
  std::shared_ptr<ros::Publisher<nav_msgs::msg::Path>> guide_path;
  std::shared_ptr<ros::Subscription<nav_msgs::msg::Odometry>> odom;
  std::shared_ptr<ros::Subscription<sensor_msgs::msg::PointCloud2>> cloud;
  std::shared_ptr<ros::AnyDurabilitySubscription<nav_msgs::msg::Path>> plan;
  std::shared_ptr<ros::AnyDurabilitySubscription<geometry_msgs::msg::PoseArray>> waypoints;
  std::shared_ptr<ros::AnyDurabilitySubscription<std_msgs::msg::Float32MultiArray>> waypoint_speeds;
  std::unique_ptr<ros::Timer> timer;
  std::unique_ptr<ros::Timer> watchdog;
};

PlannerComponent::PlannerComponent(ros::Context& context, ros::NodeOptions options)
    : node_(context, std::move(options)) {
  declareParameters();
  node_.finishParameters();
  planner_.emplace(params_);
  enableLiveTuning();
  createEndpoints();
  node_.logger().info(
      "planning on " + node_.resolve("plan") + " or " + node_.resolve("waypoints") + " with " +
      node_.resolve("odom") + " and " + node_.resolve("obstacle_points") + ", publishing " +
      node_.resolve("local_plan") + " and " + node_.resolve("guide_path") + " at " +
      fixed(settings_.rate_hz, 1) + " Hz, d_safe " + fixed(params_.safeDistance(), 3) + " m");
}

PlannerComponent::~PlannerComponent() = default;

void PlannerComponent::onShutdown() {
  node_.logger().info("shutdown after " + std::to_string(cycles_) + " cycles");
}

std::uint64_t PlannerComponent::rejectedCount(const std::string& topic) const {
  return warnings_.count(topic);
}

void PlannerComponent::createEndpoints() {
  endpoints_ = std::make_unique<Endpoints>();
  auto& e = *endpoints_;
  e.local_plan = node_.createPublisher<nav_msgs::msg::Path>("local_plan", ros::Qos::defaults(1));
  e.guide_path = node_.createPublisher<nav_msgs::msg::Path>("guide_path", ros::Qos::defaults(1));
  e.odom = node_.createSubscription<nav_msgs::msg::Odometry>(
      "odom", ros::Qos::sensorData(),
      [this](const std::shared_ptr<const nav_msgs::msg::Odometry>& m) { onOdometry(*m); });
  e.cloud = node_.createSubscription<sensor_msgs::msg::PointCloud2>(
      "obstacle_points", ros::Qos::bestEffortLatest(),
      [this](const std::shared_ptr<const sensor_msgs::msg::PointCloud2>& m) { onCloud(*m); });
  e.plan = node_.createAnyDurabilitySubscription<nav_msgs::msg::Path>(
      "plan", ros::kMissionTopicDepth,
      [this](const std::shared_ptr<const nav_msgs::msg::Path>& m) { onPlan(*m); });
  e.waypoints = node_.createAnyDurabilitySubscription<geometry_msgs::msg::PoseArray>(
      "waypoints", ros::kMissionTopicDepth,
      [this](const std::shared_ptr<const geometry_msgs::msg::PoseArray>& m) {
        waypoints_.setPoses(m);
        tryFormWaypointPath();
      });
  e.waypoint_speeds = node_.createAnyDurabilitySubscription<std_msgs::msg::Float32MultiArray>(
      "waypoint_speeds", ros::kMissionTopicDepth,
      [this](const std::shared_ptr<const std_msgs::msg::Float32MultiArray>& m) {
        waypoints_.setSpeeds(m);
        tryFormWaypointPath();
      });
  const auto period = ros::durationFromSeconds(1.0 / settings_.rate_hz);
  e.timer = node_.createTimer(period, [this] {
    if (!last_cycle_ || now() - *last_cycle_ >= kMinCycleFraction / settings_.rate_hz) planCycle();
  });
  e.watchdog = node_.createTimer(PlannerNodeSettings::kWatchdogPeriod, [this] { onWatchdog(); });
}

void PlannerComponent::onWatchdog() {
  if (!node_.clock().started()) return;
  const double t = now();
  cloud_.noteRunning(t);
  if (!has_task_ || !cloud_.everReceived() || !last_cycle_) return;
  const double stale_at = cloud_.staleAt(settings_.cloud_timeout);
  if (*last_cycle_ <= stale_at && t > stale_at) planCycle();
}

double PlannerComponent::now() const { return node_.clock().nowSeconds(); }

void PlannerComponent::onOdometry(const nav_msgs::msg::Odometry& msg) {
  try {
    const auto state = conv::robotStateFromOdometry(msg);
    robot_pose_ = state.pose;
    robot_speed_ = state.speed;
    odom_received_ = now();
  } catch (const std::invalid_argument& e) {
    warnings_.reject("odom", e.what());
  }
}

void PlannerComponent::onCloud(const sensor_msgs::msg::PointCloud2& msg) {
  conv::DecodedCloud cloud;
  try {
    cloud = conv::decodeObstacleCloud(msg, settings_.max_cloud_points);
  } catch (const std::invalid_argument& e) {
    warnings_.reject("obstacle_points", e.what());
    return;
  }
  if (cloud.non_finite > 0) {
    warnings_.warn("non-finite points", node_.resolve("obstacle_points") + ": skipped " +
                                            std::to_string(cloud.non_finite) + " of " +
                                            std::to_string(cloud.non_finite + cloud.points.size()) +
                                            " points with a non-finite coordinate");
  }
  if (!odom_received_) {
    warnings_.warn("cloud before odom",
                   node_.resolve("obstacle_points") +
                       ": no odometry yet for the sensor origin: cloud not fused");
    return;
  }
  // Fused once per cloud, from the sensor at the latest odometry pose (the cloud is a few ms
  // old: < 1 cm of travel at 1.5 m/s, below the map's 0.1 m cell); the replans only query it.
  const Eigen::Vector3d origin = params_.sensorOrigin(robot_pose_);
  if (!planner_->updateMap(cloud.points, origin)) {
    warnings_.reject("obstacle_points", "cloud refused by the planner's map (too many points)");
    return;
  }
  last_cloud_ = cloud.points;
  last_sensor_origin_ = origin;
  const double t = now();
  cloud_.received(t);
  if (!last_cloud_cycle_ || t - *last_cloud_cycle_ >= kMinCycleFraction / settings_.rate_hz) {
    last_cloud_cycle_ = t;
    planCycle();
  }
}

void PlannerComponent::onPlan(const nav_msgs::msg::Path& msg) {
  try {
    auto path = conv::taskPathFromPath(msg, settings_.max_path_poses);
    setTaskPath(std::move(path.points), {}, node_.resolve("plan"));
  } catch (const std::invalid_argument& e) {
    warnings_.reject("plan", e.what());
  }
}

void PlannerComponent::tryFormWaypointPath() {
  if (waypoints_.mismatched()) {
    warnings_.rejectWaypointPair("waypoints", waypoints_.poseCount(), "waypoint_speeds",
                                 waypoints_.speedCount());
    return;
  }
  const auto pair = waypoints_.take();
  if (!pair) return;
  try {
    auto path = conv::taskPathFromWaypoints(*pair->poses, *pair->speeds, settings_.max_path_poses);
    setTaskPath(std::move(path.points), std::move(path.speeds), node_.resolve("waypoints"));
  } catch (const std::invalid_argument& e) {
    warnings_.reject("waypoints", e.what());
  }
}

void PlannerComponent::setTaskPath(std::vector<Eigen::Vector2d> points, std::vector<double> speeds,
                                   const std::string& source) {
  task_points_ = std::move(points);
  task_speeds_ = std::move(speeds);
  has_task_ = true;
  planner_->resetHotStart();
  double length = 0.0;
  for (std::size_t i = 1; i < task_points_.size(); ++i) {
    length += (task_points_[i] - task_points_[i - 1]).norm();
  }
  node_.logger().info("task path from " + source + ": " + std::to_string(task_points_.size()) +
                      " poses, " + fixed(length) + " m" +
                      (task_speeds_.empty() ? ", nominal speed" : ", with speeds"));
}

void PlannerComponent::planCycle() {
  if (!node_.clock().started()) return;  // sim time before the first /clock
  const double t = now();
  last_cycle_ = t;
  if (!odom_received_) {
    warnings_.warn("no odom", "no valid " + node_.resolve("odom") + " yet: no plan published");
    return;
  }
  const double odom_age = t - *odom_received_;
  if (odom_age > settings_.odom_timeout) {
    warnings_.warn("stale odom", node_.resolve("odom") + " is " + fixed(odom_age) +
                                     " s old (odom_timeout " + fixed(settings_.odom_timeout) +
                                     " s): no plan published");
    planner_->resetHotStart();
    return;
  }
  if (!has_task_) {
    node_.logger().logThrottled(ros::LogLevel::kInfo, "no task", kStatusPeriod,
                                "waiting for a task path on " + node_.resolve("plan") + " or " +
                                    node_.resolve("waypoints"));
    return;
  }
  if (!cloud_.everReceived()) {
    publishStop(t, "no cloud", "no valid " + node_.resolve("obstacle_points") + " yet");
    return;
  }
  if (cloud_.stale(t, settings_.cloud_timeout)) {
    publishStop(t, "stale cloud",
                node_.resolve("obstacle_points") + " is " + fixed(cloud_.age(t)) +
                    " s old (cloud_timeout " + fixed(settings_.cloud_timeout) + " s + " +
                    fixed(cloud_.grace()) + " s for this node's own stall)");
    return;
  }

  request_.pose = robot_pose_;
  request_.speed = robot_speed_;
  request_.time = t;
  request_.path.clear();
  request_.path_speeds.clear();
  if (task_points_.size() == 1) {  // a single goal: plan from the robot to it
    request_.path.emplace_back(robot_pose_.x, robot_pose_.y);
    if (!task_speeds_.empty()) request_.path_speeds.push_back(task_speeds_.front());
  }
  request_.path.insert(request_.path.end(), task_points_.begin(), task_points_.end());
  request_.path_speeds.insert(request_.path_speeds.end(), task_speeds_.begin(), task_speeds_.end());

  const planner::PlanningResult result = planner_->plan(request_);
  ++cycles_;
  if (result.status == PlanStatus::kGoalReached) {
    node_.logger().logThrottled(ros::LogLevel::kInfo, "goal reached", kStatusPeriod,
                                "end of the task path reached: stopping plan");
  } else if (!result.ok()) {
    const std::string key = planner::toString(result.status);
    const auto count = ++stops_[key];
    const char* what =
        result.status == PlanStatus::kCollisionAhead ? "plan braking ahead: " : "stopping plan: ";
    warnings_.warn("stop " + key, what + key + ": " + result.reason + " (" + std::to_string(count) +
                                      " such plans so far)");
  }
  if (last_status_ != result.status) {
    if (last_status_) {
      node_.logger().info(std::string("planner status ") + planner::toString(*last_status_) +
                          " -> " + planner::toString(result.status));
    }
    last_status_ = result.status;
  }
  node_.logger().logThrottled(
      ros::LogLevel::kInfo, "status", kStatusPeriod,
      "status: " + std::to_string(cycles_) + " cycles, last " + planner::toString(result.status) +
          " in " + fixed(1e3 * result.stats.total_time) + " ms (" +
          std::to_string(result.stats.iterations) + " iterations, " +
          std::to_string(result.stats.obstacle_points) + " obstacle points in the window" +
          (result.stats.hot_started ? ", hot start)" : ")"));
  if (result.samples.empty()) return;  // only for a non-finite pose, which odometry excludes
  publish(result.samples, result.guide_path, t);
}

void PlannerComponent::publishStop(double t, const std::string& key, const std::string& reason) {
  planner_->resetHotStart();
  const auto count = ++stops_[key];
  warnings_.warn("stop " + key,
                 "stopping plan: " + reason + " (" + std::to_string(count) + " such stops so far)");
  last_status_.reset();
  // Speed 0: hold the current pose (planner_component.hpp, Safety).
  publish(planner::stoppingTrajectory(robot_pose_, 0.0, params_.max_acceleration,
                                      params_.output_spacing, t),
          {}, t);
}

void PlannerComponent::publish(const std::vector<planner::TrajectorySample>& samples,
                               const std::vector<Eigen::Vector2d>& guide, double t) {
  try {
    endpoints_->local_plan->publish(conv::localPlanMessage(samples, t));
    endpoints_->guide_path->publish(conv::guidePathMessage(guide, t));
  } catch (const std::invalid_argument& e) {
    warnings_.warn("publish", std::string("plan not published: ") + e.what());
  }
}

const parameters::Schema<PlannerNodeSettings>& plannerSettingsSchema() {
  using namespace orchard_nav::parameters;
  using S = PlannerNodeSettings;
  constexpr auto kRo = Mutability::kReadOnly;
  static const Schema<S> kSchema{
      "planner",
      {
          field<&S::rate_hz>("rate_hz", "Hz", openClosed(0, 100), kRo,
                             "planning and publishing rate"),
          field<&S::odom_timeout>("odom_timeout", "s", closed(0.001, 60), kRo,
                                  "odometry older than this: no plan is published"),
          field<&S::cloud_timeout>("cloud_timeout", "s", closed(0.001, 60), kRo,
                                   "obstacle cloud older than this: a stopping plan is published"),
          field<&S::max_cloud_points>(
              "max_cloud_points", "", closed(1, 1e9), kRo,
              "larger /obstacle_points clouds (width x height) are rejected"),
          field<&S::max_path_poses>("max_path_poses", "", closed(1, 1e9), kRo,
                                    "longer /plan or /waypoints are rejected"),
      }};
  return kSchema;
}

void PlannerComponent::declareParameters() {
  auto& p = node_.parameters();
  ros::declareSchema(p, planner::parameterSchema(), params_);
  ros::declareSchema(p, plannerSettingsSchema(), settings_);
  try {
    params_.validate();  // open bounds and cross-field rules of the schema
    plannerSettingsSchema().validate(settings_);
  } catch (const parameters::ParameterValueError& e) {
    throw ros::ParameterError(node_.fullyQualifiedName() + ": " + e.what());
  }
}

}  // namespace orchard_nav::components
