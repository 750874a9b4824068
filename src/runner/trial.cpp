#include "orchard_nav/runner/trial.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "orchard_nav/ros/discovery.hpp"
#include "orchard_nav/ros/node.hpp"
#include "orchard_nav/ros/time.hpp"
#include "orchard_nav/runner/child_process.hpp"
#include "orchard_nav/runner/topic_recorder.hpp"

namespace orchard_nav::runner {

std::string enclaveOf(const NodeLaunch& launch) { return "/orchard_nav/" + launch.name; }

namespace {

geometry_msgs::msg::Pose toPose(const Pose2D& p) {
  geometry_msgs::msg::Pose pose;
  pose.position().x(p.x);
  pose.position().y(p.y);
  pose.orientation().z(std::sin(p.theta / 2));
  pose.orientation().w(std::cos(p.theta / 2));
  return pose;
}

// An unorganised xyz float32 cloud in frame odom.
sensor_msgs::msg::PointCloud2 makeCloud(const std::vector<CloudPoint>& points) {
  sensor_msgs::msg::PointCloud2 cloud;
  cloud.header().frame_id("odom");
  const char* names[] = {"x", "y", "z"};
  for (std::uint32_t i = 0; i < 3; ++i) {
    sensor_msgs::msg::PointField field;
    field.name(names[i]);
    field.offset(4 * i);
    field.datatype(7);  // PointField::FLOAT32
    field.count(1);
    cloud.fields().push_back(field);
  }
  cloud.height(1);
  cloud.width(static_cast<std::uint32_t>(points.size()));
  cloud.is_bigendian(false);
  cloud.point_step(12);
  cloud.row_step(static_cast<std::uint32_t>(12 * points.size()));
  cloud.is_dense(true);
  cloud.data().resize(12 * points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float xyz[3] = {points[i].x, points[i].y, points[i].z};
    std::memcpy(cloud.data().data() + 12 * i, xyz, sizeof(xyz));
  }
  return cloud;
}

std::vector<std::string> commandLine(const TrialConfig& config, const NodeLaunch& launch) {
  std::vector<std::string> argv{config.bin_dir + "/" + launch.executable, "--ros-args"};
  if (!launch.params_file.empty()) {
    argv.insert(argv.end(), {"--params-file", launch.params_file});
  }
  for (const auto& [key, value] : launch.parameters) {
    argv.insert(argv.end(), {"-p", key + ":=" + value});
  }
  if (!config.keystore.empty()) argv.insert(argv.end(), {"--enclave", enclaveOf(launch)});
  return argv;
}

// The nodes' environment: the domain and, with a keystore, SROS2's variables in Enforce mode
// (a node without valid credentials exits instead of joining unsecured). An enclave override
// inherited from the shell is cleared (empty is unset for rcl): it would put every node in
// one enclave.
std::vector<std::string> nodeEnvironment(const TrialConfig& config) {
  std::vector<std::string> env = {"ROS_DOMAIN_ID=" + std::to_string(config.domain_id)};
  if (!config.keystore.empty()) {
    env.insert(env.end(),
               {"ROS_SECURITY_ENABLE=true", "ROS_SECURITY_STRATEGY=Enforce",
                "ROS_SECURITY_KEYSTORE=" + config.keystore, "ROS_SECURITY_ENCLAVE_OVERRIDE="});
  }
  return env;
}

void recordEveryTopic(TopicRecorder& recorder, int lidar_every) {
  using ros::Qos;
  // Best effort subscriptions match reliable publishers too; latched topics are read with a
  // transient local subscription so samples published before the recorder joined are kept.
  recorder.record<rosgraph_msgs::msg::Clock>("/clock", Qos::sensorData());
  recorder.record<nav_msgs::msg::Odometry>("/odom", Qos::sensorData());
  recorder.record<tf2_msgs::msg::TFMessage>("/tf", Qos::sensorData(100));
  recorder.record<sensor_msgs::msg::PointCloud2>("/ouster/points", Qos::sensorData(),
                                                 static_cast<std::uint32_t>(lidar_every));
  recorder.record<nav_msgs::msg::Odometry>("/sim/ground_truth", Qos::sensorData());
  recorder.record<geometry_msgs::msg::PoseStamped>("/sim/collision", Qos::latched());
  recorder.record<geometry_msgs::msg::Twist>("/cmd_vel", Qos::sensorData());
  recorder.record<sensor_msgs::msg::PointCloud2>("/obstacle_points", Qos::sensorData());
  recorder.record<nav_msgs::msg::Path>("/plan", Qos::latched());
  recorder.record<nav_msgs::msg::Path>("/local_plan", Qos::sensorData());
  recorder.record<nav_msgs::msg::Path>("/guide_path", Qos::sensorData());
  recorder.record<geometry_msgs::msg::PoseArray>("/waypoints", Qos::latched());
  recorder.record<std_msgs::msg::Float32MultiArray>("/waypoint_speeds", Qos::latched());
}

// A trial is a closed world of processes on this host (the runner and the nodes it starts), so
// ROS_AUTOMATIC_DISCOVERY_RANGE=OFF, under which no two processes meet, becomes LOCALHOST for
// all of them; every other setting of the shell (LOCALHOST, SUBNET, static peers, a discovery
// server) is kept, so that rviz2 or ros2 bag on the same terms can watch the trial.
ros::DiscoverySettings trialDiscovery() {
  ros::DiscoverySettings settings = ros::readDiscoverySettings();
  if (settings.range == ros::DiscoveryRange::kOff) {
    settings.range = ros::DiscoveryRange::kLocalhost;
    settings.warnings.push_back(
        "ROS_AUTOMATIC_DISCOVERY_RANGE=OFF would keep the trial's nodes (one process each) "
        "apart: the trial runs with LOCALHOST");
  }
  return settings;
}

}  // namespace

TrialResult runTrial(const TrialConfig& config, const ProgressCallback& progress) {
  if (config.mission.poses.empty()) throw std::invalid_argument("runTrial: empty mission");
  if (config.nodes.empty()) throw std::invalid_argument("runTrial: no nodes to start");
  if (config.mission.kind == TrialMission::Kind::kWaypoints &&
      config.mission.speeds.size() != config.mission.poses.size()) {
    throw std::invalid_argument("runTrial: waypoint mission needs one speed per pose");
  }
  TrialResult result;
  const ros::DiscoverySettings discovery = trialDiscovery();
  std::vector<std::string> env = ros::discoveryEnvironment(discovery);
  const std::vector<std::string> node_env = nodeEnvironment(config);
  env.insert(env.end(), node_env.begin(), node_env.end());

  // Our own participant first, so that latched samples and the recorder are in place before
  // the nodes join (nothing is lost to discovery).
  ros::Context context(ros::ContextOptions{config.domain_id, false, 8u << 20,
                                           config.keystore.empty() ? "" : kRunnerEnclave,
                                           discovery});
  if (!config.keystore.empty() && !context.secured()) {
    throw std::runtime_error(
        "a keystore is given but this process's participant is not secured: set "
        "ROS_SECURITY_ENABLE=true, ROS_SECURITY_STRATEGY=Enforce and ROS_SECURITY_KEYSTORE in its "
        "environment (orchard_nav run --keystore does)");
  }
  ros::RosArgs args;
  args.params.push_back({"", "use_sim_time", "true"});
  ros::Node node(context, ros::NodeOptions{"orchard_nav_runner", "/", args});
  node.finishParameters();

  std::unique_ptr<TopicRecorder> recorder;
  if (!config.mcap_path.empty()) {
    recorder = std::make_unique<TopicRecorder>(node, config.mcap_path);
    recordEveryTopic(*recorder, config.lidar_record_every);
  }

  std::shared_ptr<const nav_msgs::msg::Odometry> latest;
  auto truth = node.createSubscription<nav_msgs::msg::Odometry>(
      "/sim/ground_truth", ros::Qos::defaults(500),
      [&](const std::shared_ptr<const nav_msgs::msg::Odometry>& msg) {
        // A stamp that is not a normalised ROS time is not a sample of the trajectory.
        if (!ros::isNormalised(msg->header().stamp())) return;
        const double t = ros::toSeconds(msg->header().stamp());
        if (!result.trajectory.empty() && t <= result.trajectory.back().t) return;
        const auto& q = msg->pose().pose().orientation();
        result.trajectory.push_back(
            {t, msg->pose().pose().position().x(), msg->pose().pose().position().y(),
             yawFromQuaternion(q.x(), q.y(), q.z(), q.w()), msg->twist().twist().linear().x(),
             msg->twist().twist().angular().z()});
        latest = msg;
      });
  auto collision = node.createSubscription<geometry_msgs::msg::PoseStamped>(
      "/sim/collision", ros::Qos::latched(), [&](const auto&) { result.collided = true; });

  // The mission goes out only once the first ground-truth sample is in: the controller drives
  // as soon as it has a mission, and the sim's writer may match the controller's reader before
  // ours, so a mission published at once let the robot leave before the trajectory's first
  // sample (measured: the first recorded sample at x = 0.93 m, t = 2.0 s, which the closest
  // approach to the first waypoints then counted as error).
  std::shared_ptr<ros::Publisher<nav_msgs::msg::Path>> plan_pub;
  std::shared_ptr<ros::Publisher<geometry_msgs::msg::PoseArray>> waypoints_pub;
  std::shared_ptr<ros::Publisher<std_msgs::msg::Float32MultiArray>> speeds_pub;
  nav_msgs::msg::Path path;
  geometry_msgs::msg::PoseArray poses;
  std_msgs::msg::Float32MultiArray speeds;
  if (config.mission.kind == TrialMission::Kind::kPlan) {
    plan_pub = node.createPublisher<nav_msgs::msg::Path>("/plan", ros::Qos::latched());
    path.header().frame_id("odom");
    for (const auto& p : config.mission.poses) {
      geometry_msgs::msg::PoseStamped stamped;
      stamped.header().frame_id("odom");
      stamped.pose(toPose(p));
      path.poses().push_back(stamped);
    }
  } else {
    waypoints_pub =
        node.createPublisher<geometry_msgs::msg::PoseArray>("/waypoints", ros::Qos::latched());
    speeds_pub = node.createPublisher<std_msgs::msg::Float32MultiArray>("/waypoint_speeds",
                                                                        ros::Qos::latched());
    poses.header().frame_id("odom");
    for (std::size_t i = 0; i < config.mission.poses.size(); ++i) {
      poses.poses().push_back(toPose(config.mission.poses[i]));
      speeds.data().push_back(static_cast<float>(config.mission.speeds[i]));
    }
  }
  bool mission_sent = false;
  const auto sendMission = [&] {
    if (plan_pub) plan_pub->publish(path);
    if (waypoints_pub) waypoints_pub->publish(poses);
    if (speeds_pub) speeds_pub->publish(speeds);
    mission_sent = true;
  };

  std::shared_ptr<ros::Publisher<sensor_msgs::msg::PointCloud2>> cloud_pub;
  std::unique_ptr<ros::Timer> cloud_timer;
  if (!config.oracle_obstacles.empty()) {
    cloud_pub = node.createPublisher<sensor_msgs::msg::PointCloud2>("/obstacle_points",
                                                                    ros::Qos::sensorData(1));
    auto cloud =
        std::make_shared<sensor_msgs::msg::PointCloud2>(makeCloud(config.oracle_obstacles));
    cloud_timer = node.createTimer(std::chrono::milliseconds(100), [&node, cloud_pub, cloud] {
      cloud->header().stamp(ros::timeFromNanoseconds(node.clock().nowNs()));
      cloud_pub->publish(*cloud);
    });
  }

  const auto log = [&](const std::string& name) {
    return config.log_dir.empty() ? std::string("/dev/null") : config.log_dir + "/" + name + ".log";
  };
  std::vector<std::unique_ptr<ChildProcess>> children;
  for (const auto& launch : config.nodes) {
    children.push_back(
        std::make_unique<ChildProcess>(commandLine(config, launch), env, log(launch.name)));
  }

  const Pose2D& goal = config.mission.poses.back();
  const auto wall_start = std::chrono::steady_clock::now();
  double start_time = -1.0, last_report = -1.0, still_since = -1.0;
  const auto done = [&] {
    for (std::size_t i = 0; i < children.size(); ++i) {
      if (!children[i]->running()) {
        result.end_reason = config.nodes[i].name + " exited (code " +
                            std::to_string(children[i]->wait(std::chrono::milliseconds(0))) +
                            ", see " + log(config.nodes[i].name) + ")";
        return true;
      }
    }
    if (config.stop_requested != nullptr && config.stop_requested->load()) {
      result.end_reason = "interrupted";
      return true;
    }
    if (result.collided) {
      result.end_reason = "collision";
      return true;
    }
    if (!latest) {
      const double waited =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      if (waited > config.startup_timeout) {
        result.end_reason = "no /sim/ground_truth within the startup timeout";
        return true;
      }
      return false;
    }
    if (!mission_sent) sendMission();
    const double t = ros::toSeconds(latest->header().stamp());
    if (start_time < 0) start_time = t;
    result.duration = t - start_time;
    const double x = latest->pose().pose().position().x();
    const double y = latest->pose().pose().position().y();
    const double v = latest->twist().twist().linear().x();
    const double to_goal = std::hypot(goal.x - x, goal.y - y);
    if (t - last_report >= 1.0) {
      last_report = t;
      char line[160];
      std::snprintf(line, sizeof(line), "t=%6.1f s  x=%6.2f y=%6.2f  v=%5.2f m/s  %.1f m to goal",
                    result.duration, x, y, v, to_goal);
      progress(line);
    }
    if (to_goal < config.goal_tolerance && std::abs(v) < 0.05) {
      if (still_since < 0) still_since = t;
      if (t - still_since >= config.goal_settle_time) {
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
  const auto wall_limit =
      std::chrono::seconds(static_cast<int>(config.startup_timeout + config.timeout * 20 + 60));
  node.executor().spinUntil(done, wall_limit);
  if (result.end_reason.empty()) result.end_reason = "wall-clock limit";
  cloud_timer.reset();
  for (auto it = children.rbegin(); it != children.rend(); ++it) (*it)->stop();
  if (recorder) {
    result.recorded_messages = recorder->messageCount();
    recorder->close();
  }
  return result;
}

}  // namespace orchard_nav::runner
