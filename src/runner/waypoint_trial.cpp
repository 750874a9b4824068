#include "orchard_nav/runner/waypoint_trial.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "orchard_nav/geometry/pose2d.hpp"
#include "orchard_nav/ros/node.hpp"
#include "orchard_nav/runner/child_process.hpp"
#include "orchard_nav/runner/topic_recorder.hpp"

namespace orchard_nav::runner {
namespace {

geometry_msgs::msg::Pose toPose(const Pose2D& p) {
  geometry_msgs::msg::Pose pose;
  pose.position().x(p.x);
  pose.position().y(p.y);
  pose.orientation().z(std::sin(p.theta / 2));
  pose.orientation().w(std::cos(p.theta / 2));
  return pose;
}

double stampSeconds(const builtin_interfaces::msg::Time& t) {
  return static_cast<double>(t.sec()) + 1e-9 * static_cast<double>(t.nanosec());
}

}  // namespace

WaypointTrialResult runWaypointTrial(const WaypointTrialConfig& config,
                                     const std::function<void(const std::string&)>& progress) {
  const controller::Mission mission =
      controller::makePattern(config.pattern, config.spacing, config.speed);
  WaypointTrialResult result;
  for (const auto& w : mission.waypoints()) result.waypoints.push_back({w.pose.x, w.pose.y});

  const std::vector<std::string> env = {"ROS_DOMAIN_ID=" + std::to_string(config.domain_id)};
  const auto log = [&](const std::string& name) {
    return config.log_dir.empty() ? std::string("/dev/null") : config.log_dir + "/" + name + ".log";
  };
  const std::string world =
      config.world_file.empty() ? config.params_dir + "/worlds/open_field.yaml" : config.world_file;
  // No LiDAR: the controller drives the waypoints directly, as in the paper (no planner).
  ChildProcess sim({config.bin_dir + "/orchard_nav_sim", "--ros-args", "--params-file",
                    config.params_dir + "/sim.yaml", "-p", "world_file:=" + world, "-p",
                    "lidar_enabled:=false", "-p",
                    "real_time_factor:=" + std::to_string(config.real_time_factor)},
                   env, log("sim"));
  ChildProcess controller({config.bin_dir + "/orchard_nav_track_controller", "--ros-args",
                           "--params-file", config.params_dir + "/track_controller.yaml", "-p",
                           "use_sim_time:=true", "-p", "mode:=" + config.controller_mode},
                          env, log("track_controller"));

  ros::Context context(ros::ContextOptions{config.domain_id, false, 8u << 20});
  ros::RosArgs args;
  args.params.push_back({"", "use_sim_time", "true"});
  ros::Node node(context, ros::NodeOptions{"orchard_nav_runner", "/", args});
  node.finishParameters();

  auto waypoints_pub =
      node.createPublisher<geometry_msgs::msg::PoseArray>("/waypoints", ros::Qos::latched());
  auto speeds_pub =
      node.createPublisher<std_msgs::msg::Float32MultiArray>("/waypoint_speeds", ros::Qos::latched());
  std::shared_ptr<const nav_msgs::msg::Odometry> latest;
  auto truth = node.createSubscription<nav_msgs::msg::Odometry>(
      "/sim/ground_truth", ros::Qos::defaults(),
      [&](const std::shared_ptr<const nav_msgs::msg::Odometry>& msg) {
        const auto& q = msg->pose().pose().orientation();
        result.trajectory.push_back(
            {stampSeconds(msg->header().stamp()), msg->pose().pose().position().x(),
             msg->pose().pose().position().y(), yawFromQuaternion(q.x(), q.y(), q.z(), q.w()),
             msg->twist().twist().linear().x(), msg->twist().twist().angular().z()});
        latest = msg;
      });
  auto collision = node.createSubscription<geometry_msgs::msg::PoseStamped>(
      "/sim/collision", ros::Qos::latched(),
      [&](const auto&) { result.collided = true; });

  std::unique_ptr<TopicRecorder> recorder;
  if (!config.mcap_path.empty()) {
    recorder = std::make_unique<TopicRecorder>(node, config.mcap_path);
    recorder->record<nav_msgs::msg::Odometry>("/odom", ros::Qos::sensorData());
    recorder->record<nav_msgs::msg::Odometry>("/sim/ground_truth", ros::Qos::sensorData());
    recorder->record<geometry_msgs::msg::Twist>("/cmd_vel", ros::Qos::sensorData());
    recorder->record<tf2_msgs::msg::TFMessage>("/tf", ros::Qos::sensorData());
    recorder->record<geometry_msgs::msg::PoseArray>("/waypoints", ros::Qos::latched());
    recorder->record<std_msgs::msg::Float32MultiArray>("/waypoint_speeds", ros::Qos::latched());
  }

  // Both latched: the controller gets them whenever it joins.
  geometry_msgs::msg::PoseArray poses;
  poses.header().frame_id("odom");
  std_msgs::msg::Float32MultiArray speeds;
  for (const auto& w : mission.waypoints()) {
    poses.poses().push_back(toPose(w.pose));
    speeds.data().push_back(static_cast<float>(w.speed));
  }
  waypoints_pub->publish(poses);
  speeds_pub->publish(speeds);

  const controller::Waypoint& goal = mission.waypoints().back();
  double start_time = -1.0, last_report = -1.0, still_since = -1.0;
  std::size_t next_waypoint = 0;
  const auto done = [&] {
    if (!sim.running()) throw std::runtime_error("orchard_nav_sim exited early (see its log)");
    if (!controller.running()) {
      throw std::runtime_error("orchard_nav_track_controller exited early (see its log)");
    }
    if (config.stop_requested != nullptr && config.stop_requested->load()) {
      result.end_reason = "interrupted";
      return true;
    }
    if (result.collided) {
      result.end_reason = "collision";
      return true;
    }
    if (!latest) return false;
    const double t = stampSeconds(latest->header().stamp());
    if (start_time < 0) start_time = t;
    result.duration = t - start_time;
    const double x = latest->pose().pose().position().x();
    const double y = latest->pose().pose().position().y();
    while (next_waypoint < result.waypoints.size() &&
           std::hypot(result.waypoints[next_waypoint].x - x, result.waypoints[next_waypoint].y - y) <
               0.3) {
      ++next_waypoint;
    }
    if (t - last_report >= 1.0) {
      last_report = t;
      char line[160];
      std::snprintf(line, sizeof(line), "t=%6.1f s  x=%6.2f y=%6.2f  v=%4.2f m/s  waypoints passed %zu/%zu",
                    result.duration, x, y, latest->twist().twist().linear().x(), next_waypoint,
                    result.waypoints.size());
      progress(line);
    }
    const bool at_goal = std::hypot(goal.pose.x - x, goal.pose.y - y) < 0.2;
    const bool still = std::abs(latest->twist().twist().linear().x()) < 0.02;
    if (at_goal && still) {
      if (still_since < 0) still_since = t;
      if (t - still_since > 1.0) {
        result.reached_goal = true;
        result.end_reason = "goal reached";
        return true;
      }
    } else {
      still_since = -1.0;
    }
    if (result.duration > config.timeout) {
      result.end_reason = "timeout";
      return true;
    }
    return false;
  };
  node.executor().spinUntil(done, std::chrono::seconds(static_cast<int>(config.timeout * 3 + 60)));
  if (result.end_reason.empty()) result.end_reason = "interrupted";
  controller.stop();
  sim.stop();
  if (recorder) recorder->close();
  if (result.trajectory.size() >= 3) {
    result.metrics = evaluation::evaluateWaypointTrial(result.trajectory, result.waypoints);
  }
  return result;
}

}  // namespace orchard_nav::runner
