// The whole stack as separate processes over DDS for the fault tests: orchard_nav_sim (open
// field, LiDAR on, real time), the odometry relay (/sim/odom -> /odom, see odom_relay.cpp),
// perception, planner and track_controller, each started from its shipped params/<node>.yaml
// on the system clock, on a domain this test process owns (DomainLease). The test side is one
// node that gives the planner its task (/plan, straight 6 m along +x) and records every
// /cmd_vel with its receive time and the simulator's true pose and speed.
#pragma once

#include <signal.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "domain_lease.hpp"
#include "orchard_nav/ros/node.hpp"
#include "straight_task.hpp"

namespace orchard_nav::test {

using Clock = std::chrono::steady_clock;

/// One /cmd_vel as received by the test node.
struct ReceivedTwist {
  Clock::time_point at;
  double v = 0.0;
  double omega = 0.0;
  bool zero = false;  ///< all six components exactly 0
};

struct Truth {
  double x = 0.0, y = 0.0, speed = 0.0;
};

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// Seconds from `from` to `to`.
inline double secondsBetween(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

class Stack {
 public:
  /// End of the task path, (kGoalX, 0). The run is complete when the robot rests within
  /// kGoalTolerance of it along the path and within kLateralTolerance across. With /local_plan
  /// followed by Pure Pursuit (the track controller's local_plan_mode) every run, with or
  /// without a fault, ended within 0.01 m of the path (measured: 6 fault runs); with the P2P
  /// law it had ended up to 0.51 m beside it.
  static constexpr double kGoalX = 6.0;
  static constexpr double kGoalTolerance = 0.35;
  static constexpr double kLateralTolerance = 0.1;

  Stack()
      : context_(ros::ContextOptions{lease_.id(), false, 8u << 20}),
        node_(context_, ros::NodeOptions{"fault_test", "/", {}}) {
    node_.finishParameters();
    plan_pub_ = node_.createPublisher<nav_msgs::msg::Path>("/plan", ros::Qos::latched());
    cmd_sub_ = node_.createSubscription<geometry_msgs::msg::Twist>(
        "/cmd_vel", ros::Qos::defaults(10),
        [this](const std::shared_ptr<const geometry_msgs::msg::Twist>& m) {
          ReceivedTwist r{Clock::now(), m->linear().x(), m->angular().z(), false};
          r.zero = m->linear().x() == 0.0 && m->linear().y() == 0.0 && m->linear().z() == 0.0 &&
                   m->angular().x() == 0.0 && m->angular().y() == 0.0 && m->angular().z() == 0.0;
          std::lock_guard<std::mutex> lock(mutex_);
          twists_.push_back(r);
        });
    truth_sub_ = node_.createSubscription<nav_msgs::msg::Odometry>(
        "/sim/ground_truth", ros::Qos::bestEffortLatest(),
        [this](const std::shared_ptr<const nav_msgs::msg::Odometry>& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          truth_ =
              Truth{m->pose().pose().position().x(), m->pose().pose().position().y(),
                    std::hypot(m->twist().twist().linear().x(), m->twist().twist().linear().y())};
        });
  }

  ~Stack() {
    // Controller first, so that no node is left commanding a robot whose sim is gone.
    for (const char* name : {"track_controller", "planner", "perception", "odom_relay", "sim"}) {
      children_.erase(name);
    }
  }

  int domain() const { return lease_.id(); }
  std::string logPath(const std::string& name) const {
    return ::testing::TempDir() + "reliability_" + std::to_string(lease_.id()) + "_" + name +
           ".log";
  }

  /// argv of one of "sim", "odom_relay", "perception", "planner", "track_controller".
  static std::vector<std::string> command(const std::string& name) {
    if (name == "sim") {
      return {SIM_PATH,
              "--ros-args",
              "--params-file",
              PARAMS_DIR "/sim.yaml",
              "-p",
              "world_file:=" PARAMS_DIR "/worlds/open_field.yaml",
              "-r",
              "odom:=/sim/odom"};
    }
    if (name == "odom_relay") return {ODOM_RELAY_PATH};
    const std::string path = name == "perception" ? PERCEPTION_PATH
                             : name == "planner"  ? PLANNER_PATH
                                                  : TRACK_CONTROLLER_PATH;
    return {path, "--ros-args", "--params-file", PARAMS_DIR "/" + name + ".yaml"};
  }

  /// Starts (or restarts) one child, its output in logPath(name) (appended to on a restart).
  void start(const std::string& name) {
    const std::string log = logPath(name);
    const std::string previous = readFile(log);
    children_.erase(name);
    children_[name] =
        std::make_unique<ChildProcess>(command(name), std::vector<std::string>{lease_.env()}, log);
    if (!previous.empty()) previous_logs_[name] += previous;
  }
  void startAll() {
    for (const char* name : {"sim", "odom_relay", "perception", "planner", "track_controller"}) {
      start(name);
    }
  }
  ChildProcess& child(const std::string& name) { return *children_.at(name); }

  /// kill -9; returns the time it was sent.
  Clock::time_point kill(const std::string& name) {
    const auto at = Clock::now();
    child(name).signal(SIGKILL);
    child(name).wait(std::chrono::seconds(5));
    return at;
  }

  /// Every log, for a failure message.
  std::string logs() {
    std::string all;
    for (const char* name : {"sim", "odom_relay", "perception", "planner", "track_controller"}) {
      all +=
          "\n--- " + std::string(name) + " log:\n" + previous_logs_[name] + readFile(logPath(name));
    }
    return all;
  }

  /// The task: a straight 6 m path along +x from the start pose, a pose every 0.5 m.
  void publishTask() { plan_pub_->publish(straightTaskPath()); }

  bool spinUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
    return context_.executor().spinUntil(done, timeout);
  }
  void spinFor(std::chrono::milliseconds d) {
    spinUntil([] { return false; }, d);
  }

  std::optional<Truth> truth() {
    std::lock_guard<std::mutex> lock(mutex_);
    return truth_;
  }
  std::vector<ReceivedTwist> twists() {
    std::lock_guard<std::mutex> lock(mutex_);
    return twists_;
  }
  /// The newest /cmd_vel moves the robot forward.
  bool commandedMoving() {
    std::lock_guard<std::mutex> lock(mutex_);
    return !twists_.empty() && twists_.back().v > 0.05;
  }
  bool truthMovingFaster(double speed) {
    const auto t = truth();
    return t && t->speed > speed;
  }
  bool truthResting() {
    const auto t = truth();
    return t && t->speed < 0.02;
  }
  bool runComplete() {
    const auto t = truth();
    return t && std::abs(t->x - kGoalX) < kGoalTolerance && std::abs(t->y) < kLateralTolerance &&
           t->speed < 0.02;
  }

  /// Waits until every child is up and the robot drives the task (commanded and truly).
  bool waitForDriving(std::chrono::seconds timeout) {
    return spinUntil(
        [this] {
          return plan_pub_->matchedSubscriptions() > 0 && commandedMoving() &&
                 truthMovingFaster(0.2);
        },
        timeout);
  }

  /// The first /cmd_vel received at or after `after` that is a zero Twist.
  std::optional<ReceivedTwist> firstZeroAfter(Clock::time_point after) {
    for (const auto& t : twists()) {
      if (t.at >= after && t.zero) return t;
    }
    return std::nullopt;
  }
  /// Every /cmd_vel received in [from, to] has v and omega within `tolerance` of 0.
  bool allStoppedBetween(Clock::time_point from, Clock::time_point to, double tolerance) {
    for (const auto& t : twists()) {
      if (t.at >= from && t.at <= to &&
          (std::abs(t.v) > tolerance || std::abs(t.omega) > tolerance)) {
        return false;
      }
    }
    return true;
  }
  std::size_t twistsBetween(Clock::time_point from, Clock::time_point to) {
    std::size_t n = 0;
    for (const auto& t : twists()) n += t.at >= from && t.at <= to ? 1 : 0;
    return n;
  }

 private:
  DomainLease lease_;
  ros::Context context_;
  ros::Node node_;
  std::shared_ptr<ros::Publisher<nav_msgs::msg::Path>> plan_pub_;
  std::shared_ptr<ros::Subscription<geometry_msgs::msg::Twist>> cmd_sub_;
  std::shared_ptr<ros::Subscription<nav_msgs::msg::Odometry>> truth_sub_;
  std::map<std::string, std::unique_ptr<ChildProcess>> children_;
  std::map<std::string, std::string> previous_logs_;
  std::mutex mutex_;
  std::vector<ReceivedTwist> twists_;
  std::optional<Truth> truth_;
};

}  // namespace orchard_nav::test
