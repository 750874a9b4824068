#include "orchard_nav/components/planner_component.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "orchard_nav/planner/trajectory_output.hpp"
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
/// A cloud triggers a cycle unless the previous one is more recent than this many periods
/// (so cloud-triggered and timer cycles together stay below 2 x rate_hz).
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
      "plan", 1, [this](const std::shared_ptr<const nav_msgs::msg::Path>& m) { onPlan(*m); });
  e.waypoints = node_.createAnyDurabilitySubscription<geometry_msgs::msg::PoseArray>(
      "waypoints", 1, [this](const std::shared_ptr<const geometry_msgs::msg::PoseArray>& m) {
        waypoints_.setPoses(m);
        tryFormWaypointPath();
      });
  e.waypoint_speeds = node_.createAnyDurabilitySubscription<std_msgs::msg::Float32MultiArray>(
      "waypoint_speeds", 1,
      [this](const std::shared_ptr<const std_msgs::msg::Float32MultiArray>& m) {
        waypoints_.setSpeeds(m);
        tryFormWaypointPath();
      });
  const auto period = ros::durationFromSeconds(1.0 / settings_.rate_hz);
  e.timer = node_.createTimer(period, [this] { planCycle(); });
  e.watchdog = node_.createTimer(PlannerNodeSettings::kWatchdogPeriod, [this] { onWatchdog(); });
}

void PlannerComponent::onWatchdog() {
  if (!node_.clock().started() || !has_task_ || !cloud_received_ || !last_cycle_) return;
  const double stale_at = *cloud_received_ + settings_.cloud_timeout;
  if (*last_cycle_ <= stale_at && now() > stale_at) planCycle();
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
  cloud_received_ = t;
  if (!last_cycle_ || t - *last_cycle_ >= kMinCycleFraction / settings_.rate_hz) planCycle();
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
  if (!cloud_received_) {
    publishStop(t, "no cloud", "no valid " + node_.resolve("obstacle_points") + " yet");
    return;
  }
  const double cloud_age = t - *cloud_received_;
  if (cloud_age > settings_.cloud_timeout) {
    publishStop(t, "stale cloud",
                node_.resolve("obstacle_points") + " is " + fixed(cloud_age) +
                    " s old (cloud_timeout " + fixed(settings_.cloud_timeout) + " s)");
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

}  // namespace orchard_nav::components

namespace orchard_nav::components {

void PlannerComponent::declareParameters() {
  auto& p = node_.parameters();
  const planner::Parameters d;  // the core's defaults
  planner::Parameters& c = params_;
  const auto real = [&p](const char* name, double value, const char* description, double lo,
                         double hi) { return p.declare<double>(name, value, description, lo, hi); };
  const auto integer = [&p](const char* name, int value, const char* description, double lo,
                            double hi) {
    return static_cast<int>(
        p.declare<std::int64_t>(name, static_cast<std::int64_t>(value), description, lo, hi));
  };
  // Open lower bounds (> 0) are declared as >= 0 here and refused by validate() below.
  c.robot_length = real("robot_length", d.robot_length, "L, robot length [m], > 0", 0.0, 100.0);
  c.robot_width = real("robot_width", d.robot_width, "W, robot width [m], > 0", 0.0, 100.0);
  c.safety_buffer = real("safety_buffer", d.safety_buffer,
                         "delta, added to the circumscribed radius: d_safe [m], >= 0", 0.0, 100.0);
  c.spline_degree =
      integer("spline_degree", d.spline_degree, "P_b, degree of the uniform B-spline", 2, 5);
  c.knot_interval = real("knot_interval", d.knot_interval,
                         "Delta t, uniform knot interval [s], (0, 5]", 0.0, 5.0);
  c.horizon =
      real("horizon", d.horizon, "length of task path planned over [m], (0, 100]", 0.0, 100.0);
  c.nominal_speed = real("nominal_speed", d.nominal_speed,
                         "speed where the task path gives none [m/s], (0, max_speed]", 0.0, 100.0);
  c.lambda_smoothness = real("lambda_smoothness", d.lambda_smoothness,
                             "lambda_s, weight of J_s = sum ||A_i||^2, > 0", 0.0, 1e9);
  c.lambda_collision = real("lambda_collision", d.lambda_collision,
                            "lambda_c, weight of J_c = sum d_i^3, > 0", 0.0, 1e9);
  c.lambda_feasibility = real("lambda_feasibility", d.lambda_feasibility,
                              "lambda_k, weight of the feasibility term J_k, >= 0", 0.0, 1e9);
  c.lambda_velocity = real("lambda_velocity", d.lambda_velocity,
                           "lambda_v, weight of the velocity penalties in J_k, >= 0", 0.0, 1e9);
  c.lambda_acceleration =
      real("lambda_acceleration", d.lambda_acceleration,
           "lambda_a, weight of the acceleration penalties in J_k, >= 0", 0.0, 1e9);
  c.lambda_curvature =
      real("lambda_curvature", d.lambda_curvature,
           "extension: weight of the control-polygon curvature penalty, 0 off, >= 0", 0.0, 1e9);
  c.lambda_path =
      real("lambda_path", d.lambda_path,
           "extension: pull of free control points to the task path, 0 = paper, >= 0", 0.0, 1e9);
  c.lambda_clearance = real(
      "lambda_clearance", d.lambda_clearance,
      "extension: one-sided penalty on the curve within d_safe + clearance_margin, 0 = paper, >= 0",
      0.0, 1e9);
  c.curvature_max = real("curvature_max", d.curvature_max,
                         "kappa_max of the curvature extension [1/m], > 0", 0.0, 1e6);
  c.max_speed = real("max_speed", d.max_speed, "v_max, soft speed limit [m/s], > 0", 0.0, 100.0);
  c.max_acceleration =
      real("max_acceleration", d.max_acceleration,
           "a_max, soft acceleration limit and braking of stops [m/s^2], > 0", 0.0, 100.0);
  c.astar_resolution = real("astar_resolution", d.astar_resolution,
                            "cell size of the OctoMap occupancy and the A* grid [m]", 0.02, 1.0);
  c.clearance_margin =
      real("clearance_margin", d.clearance_margin,
           "optimiser's clearance buffer over d_safe for the collision set and A* [m]", 0.0, 1.0);
  c.window_margin =
      real("window_margin", d.window_margin,
           "margin around the initial trajectory for obstacles and A* [m]", 0.5, 50.0);
  c.max_iterations =
      integer("max_iterations", d.max_iterations, "iteration cap per L-BFGS solve", 1, 100000);
  c.max_solve_time =
      real("max_solve_time", d.max_solve_time,
           "wall-time cap of one cycle's optimisation, retries included [s], (0, 10]", 0.0, 10.0);
  c.gradient_tolerance = real("gradient_tolerance", d.gradient_tolerance,
                              "stop when ||grad J|| <= this * max(1, ||x||), (0, 1)", 0.0, 1.0);
  c.relative_cost_tolerance = real(
      "relative_cost_tolerance", d.relative_cost_tolerance,
      "stop when the cost fell by less than this fraction over 3 iterations, [0, 1)", 0.0, 1.0);
  c.max_retries = integer("max_retries", d.max_retries,
                          "extra optimisations when the dense post-check finds a collision", 0, 10);
  c.retry_collision_gain = real("retry_collision_gain", d.retry_collision_gain,
                                "factor on lambda_c at each retry", 1.0, 100.0);
  c.check_min_step =
      real("check_min_step", d.check_min_step,
           "smallest step of the dense post-check along the curve [m], (0, 0.5]", 0.0, 0.5);
  c.hot_start = p.declare<bool>("hot_start", d.hot_start,
                                "start from the previous cycle's solution shifted to now");
  // Extensions beyond the paper: false gives the paper's form (params/paper_pure.yaml).
  auto extension = [&](const char* name, bool value, const char* what) {
    return p.declare<bool>(name, value, std::string("extension, false = paper: ") + what);
  };
  c.rejoin_blend = extension("rejoin_blend", d.rejoin_blend,
                             "Phi_0 blends from the robot's offset into the task path");
  c.rejoin_length_per_offset =
      real("rejoin_length_per_offset", d.rejoin_length_per_offset,
           "rejoin blend length per metre of offset from the path (the return leg)", 0.5, 20.0);
  c.free_start_acceleration = extension("free_start_acceleration", d.free_start_acceleration,
                                        "the start acceleration is optimised");
  c.start_from_previous_plan =
      extension("start_from_previous_plan", d.start_from_previous_plan,
                "start speed and normal acceleration from the previous plan");
  c.start_speed_recovery = extension("start_speed_recovery", d.start_speed_recovery,
                                     "start tangential acceleration towards the path speed");
  c.retry_push_anchors = extension("retry_push_anchors", d.retry_push_anchors,
                                   "retries push anchors away along the distance gradient");
  c.astar_two_tier = extension("astar_two_tier", d.astar_two_tier,
                               "A* may enter clearance_margin at a cost in narrow gaps");
  c.astar_side_hysteresis = extension("astar_side_hysteresis", d.astar_side_hysteresis,
                                      "A* prefers the previous cycle's detour side");
  c.brake_before_collision =
      extension("brake_before_collision", d.brake_before_collision,
                "a collision far ahead brakes before it (collision_ahead) instead of stopping");
  c.hot_start_max_deviation = real(
      "hot_start_max_deviation", d.hot_start_max_deviation,
      "reuse the previous solution only if it passes this close to the robot [m], > 0", 0.0, 100.0);
  c.output_spacing = real("output_spacing", d.output_spacing,
                          "arc-length spacing of the /local_plan poses [m]", 0.01, 2.0);
  c.map_window_radius =
      real("map_window_radius", d.map_window_radius,
           "half side of the fused map's square window [m], >= horizon + window_margin + 1", 1.0,
           1000.0);
  c.map_prob_hit =
      real("map_prob_hit", d.map_prob_hit, "fused map P(occupied | hit), (0.5, 1)", 0.5, 1.0);
  c.map_prob_miss = real("map_prob_miss", d.map_prob_miss,
                         "fused map P(occupied | ray through), (0, 0.5)", 0.0, 0.5);
  c.map_clamp_min = real("map_clamp_min", d.map_clamp_min,
                         "fused map lower probability clamp, (0, 0.5)", 0.0, 0.5);
  c.map_clamp_max = real("map_clamp_max", d.map_clamp_max,
                         "fused map upper probability clamp, (0.5, 1)", 0.5, 1.0);
  c.map_point_spacing =
      real("map_point_spacing", d.map_point_spacing,
           "sub-grid of the points kept per map cell [m], (0, astar_resolution]", 0.0, 1.0);
  c.map_miss_height_tolerance =
      real("map_miss_height_tolerance", d.map_miss_height_tolerance,
           "a ray clears a cell only within its hit heights +- this [m], >= 0", 0.0, 10.0);
  c.sensor_x = real("sensor_x", d.sensor_x, "sensor origin in base_link, x [m]", -100.0, 100.0);
  c.sensor_y = real("sensor_y", d.sensor_y, "sensor origin in base_link, y [m]", -100.0, 100.0);
  c.sensor_z = real("sensor_z", d.sensor_z, "sensor origin in base_link, z [m]", -100.0, 100.0);
  c.max_obstacle_points = integer("max_obstacle_points", d.max_obstacle_points,
                                  "most obstacle points the planner accepts per cycle", 1, 1e9);
  c.max_path_points = integer("max_path_points", d.max_path_points,
                              "most task-path points the planner accepts per cycle", 2, 1e9);

  auto& s = settings_;
  s.rate_hz = real("rate_hz", s.rate_hz, "planning and publishing rate [Hz], (0, 100]", 0.0, 100.0);
  s.odom_timeout = real("odom_timeout", s.odom_timeout,
                        "odometry older than this: no plan is published [s]", 0.001, 60.0);
  s.cloud_timeout =
      real("cloud_timeout", s.cloud_timeout,
           "obstacle cloud older than this: a stopping plan is published [s]", 0.001, 60.0);
  s.max_cloud_points = static_cast<std::size_t>(p.declare<std::int64_t>(
      "max_cloud_points", static_cast<std::int64_t>(s.max_cloud_points),
      "larger /obstacle_points clouds (width x height) are rejected", 1.0, 1e9));
  s.max_path_poses = static_cast<std::size_t>(
      p.declare<std::int64_t>("max_path_poses", static_cast<std::int64_t>(s.max_path_poses),
                              "longer /plan or /waypoints are rejected", 1.0, 1e9));
  if (!(s.rate_hz > 0.0)) {
    throw ros::ParameterError(node_.fullyQualifiedName() +
                              ": parameter 'rate_hz' must be > 0 (got " +
                              std::to_string(s.rate_hz) + ")");
  }
  try {
    params_.validate();  // the core's messages name the field, which is the parameter's name
  } catch (const std::invalid_argument& e) {
    throw ros::ParameterError(node_.fullyQualifiedName() + ": " + e.what());
  }
}

}  // namespace orchard_nav::components
