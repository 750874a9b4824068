// Test side of the track_controller DDS tests: a "tester" node on its own Context that plays
// localisation (/odom at 20 Hz while enabled), the operator (/waypoints + /waypoint_speeds,
// Trigger clients) and the planner (/local_plan), and records every /cmd_vel it receives.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "orchard_nav/ros/node.hpp"

namespace orchard_nav::test {

inline geometry_msgs::msg::Pose planarPose(double x, double y) {
  geometry_msgs::msg::Pose p;
  p.position().x(x);
  p.position().y(y);
  p.orientation().w(1.0);
  return p;
}

class Tester {
 public:
  /// @param initial_pose the odometry published from the start (every 50 ms).
  explicit Tester(int domain, const geometry_msgs::msg::Pose& initial_pose = planarPose(0.0, 0.0))
      : context_(ros::ContextOptions{domain, false, 1u << 20}),
        node_(context_, ros::NodeOptions{"tester", "/", {}}) {
    node_.finishParameters();
    odom_pub_ = node_.createPublisher<nav_msgs::msg::Odometry>("/odom", ros::Qos::defaults());
    waypoints_pub_ =
        node_.createPublisher<geometry_msgs::msg::PoseArray>("/waypoints", ros::Qos::latched());
    speeds_pub_ = node_.createPublisher<std_msgs::msg::Float32MultiArray>("/waypoint_speeds",
                                                                          ros::Qos::latched());
    plan_pub_ = node_.createPublisher<nav_msgs::msg::Path>("/local_plan", ros::Qos::defaults(1));
    cmd_sub_ = node_.createSubscription<geometry_msgs::msg::Twist>(
        "/cmd_vel", ros::Qos::defaults(),
        [this](const std::shared_ptr<const geometry_msgs::msg::Twist>& m) {
          twists.push_back(*m);
        });
    for (const char* name : {"start", "stop", "reset"}) {
      clients_.push_back(
          node_.createClient<ros::TriggerService>(std::string("/track_controller/") + name));
    }
    odom_.pose().pose(initial_pose);
    odom_.header().frame_id("odom");
    odom_.child_frame_id("base_link");
    odom_timer_ = node_.createTimer(std::chrono::milliseconds(50), [this] {
      if (publish_odom) odom_pub_->publish(odom_);
      if (plan_) plan_pub_->publish(*plan_);
    });
  }

  ros::Executor& executor() { return context_.executor(); }
  ros::Node& node() { return node_; }

  /// Spins until `done` or `timeout`; returns done().
  bool waitFor(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
    return executor().spinUntil(done, timeout);
  }
  void spinFor(std::chrono::milliseconds duration) {
    executor().spinUntil([] { return false; }, duration);
  }

  /// Waits until the controller's subscriptions, /cmd_vel and the services have matched ours.
  bool waitForController(std::chrono::milliseconds timeout) {
    return waitFor(
        [this] {
          if (odom_pub_->matchedSubscriptions() == 0 ||
              waypoints_pub_->matchedSubscriptions() == 0 ||
              speeds_pub_->matchedSubscriptions() == 0 || plan_pub_->matchedSubscriptions() == 0 ||
              cmd_sub_->matchedPublishers() == 0) {
            return false;
          }
          for (auto& c : clients_) {
            if (!c->serviceReady()) return false;
          }
          return true;
        },
        timeout);
  }

  void setOdometry(const geometry_msgs::msg::Pose& pose) { odom_.pose().pose(pose); }

  /// Straight waypoints along +x at 1 m spacing from x = 1, all at `speed`.
  void sendWaypoints(int n, float speed, int n_speeds = -1) {
    geometry_msgs::msg::PoseArray poses;
    poses.header().frame_id("odom");
    for (int i = 0; i < n; ++i) poses.poses().push_back(planarPose(1.0 + i, 0.0));
    std_msgs::msg::Float32MultiArray speeds;
    speeds.data(std::vector<float>(static_cast<std::size_t>(n_speeds < 0 ? n : n_speeds), speed));
    waypoints_pub_->publish(poses);
    speeds_pub_->publish(speeds);
  }

  /// Republishes a local plan every 50 ms (null: stop): poses along +x every 0.5 m, 1 s apart.
  void streamPlan(bool on) {
    if (!on) {
      plan_.reset();
      return;
    }
    plan_ = std::make_shared<nav_msgs::msg::Path>();
    plan_->header().frame_id("odom");
    for (int i = 0; i < 8; ++i) {
      geometry_msgs::msg::PoseStamped s;
      s.pose(planarPose(0.5 * i, 0.0));
      s.header().stamp().sec(100 + i);
      plan_->poses().push_back(s);
    }
  }

  /// Calls start (0), stop (1) or reset (2) and returns the reply, if one came.
  std::optional<std_srvs::srv::Trigger_Response> call(int which) {
    return clients_[static_cast<std::size_t>(which)]->call(std_srvs::srv::Trigger_Request(),
                                                           std::chrono::seconds(5));
  }

  /// Clears the record, waits for `n` more commands and returns them.
  std::vector<geometry_msgs::msg::Twist> nextTwists(std::size_t n) {
    twists.clear();
    waitFor([&] { return twists.size() >= n; }, std::chrono::seconds(5));
    return twists;
  }

  static bool isZero(const geometry_msgs::msg::Twist& t) {
    return t.linear().x() == 0.0 && t.linear().y() == 0.0 && t.linear().z() == 0.0 &&
           t.angular().x() == 0.0 && t.angular().y() == 0.0 && t.angular().z() == 0.0;
  }
  static bool moving(const geometry_msgs::msg::Twist& t) { return t.linear().x() > 0.0; }
  /// Waits until a command that moves the robot arrives.
  bool waitForMotion(std::chrono::milliseconds timeout) {
    twists.clear();
    return waitFor(
        [&] {
          for (const auto& t : twists) {
            if (moving(t)) return true;
          }
          return false;
        },
        timeout);
  }

  bool publish_odom = true;
  std::vector<geometry_msgs::msg::Twist> twists;

 private:
  ros::Context context_;
  ros::Node node_;
  nav_msgs::msg::Odometry odom_;
  std::shared_ptr<nav_msgs::msg::Path> plan_;
  std::shared_ptr<ros::Publisher<nav_msgs::msg::Odometry>> odom_pub_;
  std::shared_ptr<ros::Publisher<geometry_msgs::msg::PoseArray>> waypoints_pub_;
  std::shared_ptr<ros::Publisher<std_msgs::msg::Float32MultiArray>> speeds_pub_;
  std::shared_ptr<ros::Publisher<nav_msgs::msg::Path>> plan_pub_;
  std::shared_ptr<ros::Subscription<geometry_msgs::msg::Twist>> cmd_sub_;
  std::vector<std::shared_ptr<ros::ServiceClient<ros::TriggerService>>> clients_;
  std::unique_ptr<ros::Timer> odom_timer_;
};

}  // namespace orchard_nav::test
