#include "orchard_nav/components/sim_component.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "message_conversions.hpp"
#include "orchard_nav/ros/schema_parameters.hpp"
#include "orchard_nav/ros/time.hpp"
#include "orchard_nav/sim/real_time_pacer.hpp"
#include "orchard_nav/sim/simulator.hpp"
#include "sim_conversions.hpp"
#include "sim_world_file.hpp"
#include "text_format.hpp"

namespace orchard_nav::components {
namespace {

namespace conv = sim_conversions;
using msg_conv::kOdomFrame;
using text_format::fixed;
using SteadyClock = std::chrono::steady_clock;

constexpr const char* kBaseFrame = "base_link";
// A tick steps until it has spent this much wall time or advanced this much sim time, then
// lets the executor serve cmd_vel and other callbacks before the next tick (so commands are
// applied within 50 ms of sim time even far faster than real time).
constexpr auto kTickBudget = std::chrono::milliseconds(20);
constexpr double kTickMaxSimSeconds = 0.05;
constexpr auto kLagLogPeriod = std::chrono::seconds(5);

SimNodeSettings declareSettings(ros::ParameterStore& p) {
  SimNodeSettings s;
  ros::declareSchema(p, simSettingsSchema(), s);
  try {
    validateSimSettings(s);
  } catch (const parameters::ParameterValueError& e) {
    throw ros::ParameterError(e.what());
  }
  return s;
}

std::string describe(const sim::World& world, const sim::ObjectRef& object) {
  std::string out = sim::toString(object.kind);
  switch (object.kind) {
    case sim::ObjectKind::kTrunk:
    case sim::ObjectKind::kCanopy: {
      const sim::Tree& tree = world.trees().at(object.index);
      out += " of the tree at row " + std::to_string(tree.row) + ", plant " +
             std::to_string(tree.plant);
      break;
    }
    case sim::ObjectKind::kBox:
      out += " '" + world.boxes().at(object.index).name + "'";
      break;
    case sim::ObjectKind::kCylinder:
      out += " '" + world.cylinders().at(object.index).name + "'";
      break;
    default:
      break;
  }
  return out;
}

}  // namespace

struct SimComponent::State {
  State(ros::Context& context, ros::NodeOptions options);

  void tick();
  void stepOnce();
  void publishDue();
  void reportCollision();
  void onCommand(const geometry_msgs::msg::Twist& msg);
  sim::VelocityCommand heldCommand();

  ros::Node node;
  SimNodeSettings settings;
  std::unique_ptr<sim::Simulator> simulator;
  conv::OdometryNoise odom_noise;
  conv::OdometryNoise exact;

  // Pacing (real_time_pacer.hpp): behind real_time_factor, the world slows; it never bursts.
  std::unique_ptr<sim::RealTimePacer> pacer;
  bool started = false;
  SteadyClock::time_point wall_origin;
  SteadyClock::time_point lag_report_wall;
  double lag_report_sim = 0.0;
  std::uint64_t clock_ticks = 0;  // /clock samples published; the next is due at this / rate

  sim::VelocityCommand command;
  double command_time = -std::numeric_limits<double>::infinity();  // sim time of receipt
  bool command_stale = true;
  std::uint64_t accepted_commands = 0;
  std::uint64_t rejected_commands = 0;
  bool collision_reported = false;

  std::shared_ptr<ros::Publisher<rosgraph_msgs::msg::Clock>> clock_pub;
  std::shared_ptr<ros::Publisher<nav_msgs::msg::Odometry>> odom_pub;
  std::shared_ptr<ros::Publisher<tf2_msgs::msg::TFMessage>> tf_pub;
  std::shared_ptr<ros::Publisher<tf2_msgs::msg::TFMessage>> tf_static_pub;
  std::shared_ptr<ros::Publisher<sensor_msgs::msg::PointCloud2>> cloud_pub;
  std::shared_ptr<ros::Publisher<nav_msgs::msg::Odometry>> ground_truth_pub;
  std::shared_ptr<ros::Publisher<geometry_msgs::msg::PoseStamped>> collision_pub;
  std::shared_ptr<ros::Subscription<geometry_msgs::msg::Twist>> cmd_sub;
  std::unique_ptr<ros::Timer> timer;  // last: destroyed first
};

SimComponent::State::State(ros::Context& context, ros::NodeOptions options)
    : node(context, std::move(options)) {
  settings = declareSettings(node.parameters());
  if (node.clock().isSimTime()) {
    throw ros::ParameterError(
        "use_sim_time: the sim is the /clock source and cannot follow it; expected false");
  }
  SimWorldFile file;
  try {
    file = loadSimWorldFile(settings.world_file);
  } catch (const std::invalid_argument& e) {
    throw ros::ParameterError(std::string("world_file: ") + e.what());
  }
  sim::SimulatorParameters& sp = file.simulator;
  sp.physics_dt = settings.physics_dt;
  sp.localisation_rate = settings.odom_rate_hz;
  sp.lidar_enabled = settings.lidar_enabled;
  sp.lidar.columns = static_cast<int>(settings.lidar_columns);
  sp.initial_x = settings.initial_pose[0];
  sp.initial_y = settings.initial_pose[1];
  sp.initial_yaw = settings.initial_pose[2];
  try {
    simulator = std::make_unique<sim::Simulator>(
        sim::World(file.world, static_cast<std::uint64_t>(settings.world_seed)), sp,
        static_cast<std::uint64_t>(settings.seed));
  } catch (const std::invalid_argument& e) {
    throw ros::ParameterError(std::string("simulator: ") + e.what());
  }
  odom_noise = conv::odometryNoise(sp.localisation);
  exact.unmeasured_variance = 0.0;
  // Live tuning (cmd_timeout): a request runs on the executor between two ticks.
  node.parameters().setChangeHandler([this](const ros::ParameterChanges& changes) {
    SimNodeSettings next = settings;
    for (const auto& [name, value] : changes)
      ros::applyChange(simSettingsSchema(), next, name, value);
    try {
      validateSimSettings(next);
    } catch (const parameters::ParameterValueError& e) {
      return std::string(e.what());
    }
    settings = next;
    return std::string();
  });
  node.finishParameters();

  clock_pub = node.createPublisher<rosgraph_msgs::msg::Clock>("/clock", ros::Qos::sensorData(1));
  odom_pub = node.createPublisher<nav_msgs::msg::Odometry>("odom", ros::Qos::defaults(10));
  tf_pub = node.createPublisher<tf2_msgs::msg::TFMessage>("/tf", ros::Qos::defaults(100));
  // The mounted LiDAR, as robot_state_publisher publishes fixed joints on a robot: latched
  // (tf2_ros StaticBroadcasterQoS: reliable, transient local, depth 1), once.
  tf_static_pub = node.createPublisher<tf2_msgs::msg::TFMessage>("/tf_static", ros::Qos::latched());
  const sim::LidarParameters& lidar = simulator->lidar().parameters();
  tf_static_pub->publish(conv::toStaticTransformMessage(lidar.mountingPose(), simulator->time(),
                                                        kBaseFrame, lidar.frame_id));
  cloud_pub =
      node.createPublisher<sensor_msgs::msg::PointCloud2>("ouster/points", ros::Qos::sensorData());
  // 10 s of 50 Hz samples: a reader stalled on a loaded host (the scenario runner records the
  // trajectory from this topic) catches up instead of losing the samples a depth of 10 dropped
  // (measured: 4.5 s missing from a waypoint run at real_time_factor 2).
  ground_truth_pub =
      node.createPublisher<nav_msgs::msg::Odometry>("sim/ground_truth", ros::Qos::defaults(500));
  collision_pub =
      node.createPublisher<geometry_msgs::msg::PoseStamped>("sim/collision", ros::Qos::latched());
  cmd_sub = node.createSubscription<geometry_msgs::msg::Twist>(
      "cmd_vel", ros::Qos::defaults(10),
      [this](const std::shared_ptr<const geometry_msgs::msg::Twist>& msg) { onCommand(*msg); });
  const auto period = std::max<std::chrono::nanoseconds>(
      std::chrono::milliseconds(1),
      ros::durationFromSeconds(settings.physics_dt / settings.real_time_factor));
  sim::PacingParameters pacing;
  pacing.real_time_factor = settings.real_time_factor;
  pacing.physics_dt = settings.physics_dt;
  pacing.tick_period = std::chrono::duration<double>(period).count();
  pacing.max_catch_up = settings.physics_dt;  // one step more than a normal tick, at most
  pacing.max_tick_advance = std::max(kTickMaxSimSeconds, settings.physics_dt);
  pacer = std::make_unique<sim::RealTimePacer>(pacing);
  timer = node.createTimer(period, [this] { tick(); });

  node.logger().info(
      "world " + (settings.world_file.empty() ? std::string("(defaults)") : settings.world_file) +
      ": " + std::to_string(simulator->world().trees().size()) + " trees, " +
      std::to_string(simulator->world().boxes().size() + simulator->world().cylinders().size()) +
      " obstacles; real_time_factor " + fixed(settings.real_time_factor, 2) + ", LiDAR " +
      (settings.lidar_enabled ? "64 x " + std::to_string(settings.lidar_columns) : "off"));
}

void SimComponent::State::tick() {
  const auto now = SteadyClock::now();
  if (!started) {
    started = true;
    wall_origin = lag_report_wall = now;
    lag_report_sim = simulator->time();
    publishDue();  // the t = 0 clock, localisation sample and scan
  }
  const std::int64_t steps =
      pacer->stepsDue(std::chrono::duration<double>(now - wall_origin).count(), simulator->time());
  const auto deadline = now + kTickBudget;
  for (std::int64_t i = 0; i < steps; ++i) {
    stepOnce();
    if (SteadyClock::now() > deadline) break;  // what is left is owed, or forgiven next tick
  }
  if (pacer->fellBehind()) {
    const auto after = SteadyClock::now();
    const double wall = std::chrono::duration<double>(after - lag_report_wall).count();
    // Rates over less than a second of wall time (start-up, the first scans) mislead.
    if (wall >= 1.0 &&
        node.logger().logThrottled(
            ros::LogLevel::kWarn, "behind", kLagLogPeriod,
            "cannot keep real_time_factor " + fixed(settings.real_time_factor, 2) +
                ": running at " + fixed((simulator->time() - lag_report_sim) / wall, 2) +
                "x real time" + (settings.lidar_enabled ? " (LiDAR ray casting)" : "") + "; " +
                fixed(pacer->forgivenSeconds(), 1) + " s of sim time not run so far")) {
      lag_report_wall = after;
      lag_report_sim = simulator->time();
    }
  }
}

sim::VelocityCommand SimComponent::State::heldCommand() {
  const bool stale = simulator->time() - command_time > settings.cmd_timeout;
  if (stale && !command_stale && accepted_commands > 0) {
    node.logger().warn("no valid cmd_vel for " + fixed(settings.cmd_timeout, 2) +
                       " s of sim time: commanding zero speed");
  }
  command_stale = stale;
  return stale ? sim::VelocityCommand{} : command;
}

void SimComponent::State::stepOnce() {
  simulator->step(heldCommand(), settings.physics_dt);
  publishDue();
  if (!collision_reported && simulator->firstCollision()) reportCollision();
}

void SimComponent::State::publishDue() {
  const double t = simulator->time();
  // Clock first, so that a use_sim_time subscriber has the time of what follows.
  if (t * settings.clock_rate_hz + 1e-9 >= static_cast<double>(clock_ticks)) {
    clock_pub->publish(conv::toClockMessage(t));
    clock_ticks = static_cast<std::uint64_t>(std::floor(t * settings.clock_rate_hz + 1e-9)) + 1;
  }
  if (const auto m = simulator->takeMeasurement()) {
    odom_pub->publish(conv::toOdometry(msg_conv::toPoseMessage(m->pose), m->twist, odom_noise,
                                       m->stamp, kOdomFrame, kBaseFrame));
    tf_pub->publish(conv::toTransformMessage(m->pose, m->stamp, kOdomFrame, kBaseFrame));
    ground_truth_pub->publish(conv::toOdometry(conv::toPoseMessage(simulator->trueBasePose3d()),
                                               simulator->trueTwist(), exact, t, kOdomFrame,
                                               kBaseFrame));
  }
  if (auto scan = simulator->scan()) {
    cloud_pub->publish(msg_conv::toPointCloud2(std::move(scan->cloud)));
  }
}

void SimComponent::State::reportCollision() {
  collision_reported = true;
  const sim::CollisionEvent& event = *simulator->firstCollision();
  const Pose2D& pose = simulator->truePose();
  node.logger().error("collision at t = " + fixed(event.time, 2) + " s with the " +
                      describe(simulator->world(), event.object) + " (true pose x " +
                      fixed(pose.x, 3) + " m, y " + fixed(pose.y, 3) + " m, yaw " +
                      fixed(pose.theta, 3) + " rad)");
  collision_pub->publish(conv::toPoseStamped(conv::toPoseMessage(simulator->trueBasePose3d()),
                                             event.time, kOdomFrame));
}

void SimComponent::State::onCommand(const geometry_msgs::msg::Twist& msg) {
  const std::optional<sim::VelocityCommand> c = conv::toVelocityCommand(msg);
  if (!c) {
    ++rejected_commands;
    node.logger().logThrottled(ros::LogLevel::kWarn, "cmd_vel", std::chrono::seconds(1),
                               "rejected a cmd_vel with a non-finite component (" +
                                   std::to_string(rejected_commands) + " so far)");
    return;
  }
  ++accepted_commands;
  command = *c;
  command_time = simulator->time();
}

SimComponent::SimComponent(ros::Context& context, ros::NodeOptions options)
    : state_(std::make_unique<State>(context, std::move(options))) {}

SimComponent::~SimComponent() = default;

void SimComponent::onShutdown() {
  const State& s = *state_;
  std::string summary = "stopping at sim time " + fixed(s.simulator->time(), 2) + " s; " +
                        std::to_string(s.accepted_commands) + " cmd_vel accepted, " +
                        std::to_string(s.rejected_commands) + " rejected; ";
  if (const auto& c = s.simulator->firstCollision()) {
    summary += "collided at t = " + fixed(c->time, 2) + " s";
  } else {
    summary += "no collision, minimum clearance " +
               fixed(s.simulator->minimumClearanceSoFar().distance, 3) + " m";
  }
  state_->node.logger().info(summary);
}

ros::Node& SimComponent::node() { return state_->node; }
const SimNodeSettings& SimComponent::settings() const { return state_->settings; }
double SimComponent::simTime() const { return state_->simulator->time(); }
std::uint64_t SimComponent::rejectedCommands() const { return state_->rejected_commands; }

}  // namespace orchard_nav::components
