// Node-by-node swap (docs/design.md section 1): our orchard_nav_sim, unchanged, is driven by a
// foreign controller (a Cyclone DDS C program, foreign_controller.c) instead of our
// track_controller. The sim only knows the wire contract: /cmd_vel in, /odom out. This test
// plays the operator (it publishes the goal on /waypoints) and the evaluator (it reads the true
// pose on /sim/ground_truth), both on our Fast DDS layer.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>

#include "child_process.hpp"
#include "orchard_nav/ros/messages.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav {
namespace {

struct Planar {
  double x = 0.0, y = 0.0, speed = 0.0;
};

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

class InteropNodeSwap : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = test::testDomainId(71);
    const std::string env = "ROS_DOMAIN_ID=" + std::to_string(domain_);
    const std::string tmp = ::testing::TempDir();
    sim_log_ = tmp + "node_swap_sim.log";
    controller_log_ = tmp + "node_swap_foreign_controller.log";
    sim_ = std::make_unique<test::ChildProcess>(
        std::vector<std::string>{SIM_PATH, "--ros-args", "--params-file", PARAMS_DIR "/sim.yaml",
                                 "-p", "world_file:=" PARAMS_DIR "/worlds/open_field.yaml", "-p",
                                 "lidar_enabled:=false", "-p", "real_time_factor:=5"},
        std::vector<std::string>{env}, sim_log_);
    controller_ =
        std::make_unique<test::ChildProcess>(std::vector<std::string>{FOREIGN_CONTROLLER_PATH},
                                             std::vector<std::string>{env}, controller_log_);

    context_ = std::make_unique<ros::Context>(ros::ContextOptions{domain_, false, 8u << 20});
    node_ = std::make_unique<ros::Node>(*context_, ros::NodeOptions{"swap_test", "/", {}});
    node_->finishParameters();
    goal_pub_ =
        node_->createPublisher<geometry_msgs::msg::PoseArray>("/waypoints", ros::Qos::latched());
    truth_sub_ = node_->createSubscription<nav_msgs::msg::Odometry>(
        "/sim/ground_truth", ros::Qos::bestEffortLatest(),
        [this](const std::shared_ptr<const nav_msgs::msg::Odometry>& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          truth_ =
              Planar{m->pose().pose().position().x(), m->pose().pose().position().y(),
                     std::hypot(m->twist().twist().linear().x(), m->twist().twist().linear().y())};
        });
    cmd_sub_ = node_->createSubscription<geometry_msgs::msg::Twist>(
        "/cmd_vel", ros::Qos::defaults(),
        [this](const std::shared_ptr<const geometry_msgs::msg::Twist>& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          ++commands_;
          max_command_speed_ = std::max(max_command_speed_, std::abs(m->linear().x()));
        });
  }

  void TearDown() override {
    cmd_sub_.reset();
    truth_sub_.reset();
    goal_pub_.reset();
    node_.reset();
    context_.reset();
    EXPECT_EQ(controller_->stop(), 0) << "foreign controller log:\n" << readFile(controller_log_);
    EXPECT_EQ(sim_->stop(), 0) << "sim log:\n" << readFile(sim_log_);
  }

  std::optional<Planar> truth() {
    std::lock_guard<std::mutex> lock(mutex_);
    return truth_;
  }
  bool spinUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
    return context_->executor().spinUntil(done, timeout);
  }
  std::string logs() {
    return "\n--- sim log:\n" + readFile(sim_log_) + "\n--- foreign controller log:\n" +
           readFile(controller_log_);
  }

  int domain_ = 0;
  std::string sim_log_, controller_log_;
  std::unique_ptr<test::ChildProcess> sim_, controller_;
  std::unique_ptr<ros::Context> context_;
  std::unique_ptr<ros::Node> node_;
  std::shared_ptr<ros::Publisher<geometry_msgs::msg::PoseArray>> goal_pub_;
  std::shared_ptr<ros::Subscription<nav_msgs::msg::Odometry>> truth_sub_;
  std::shared_ptr<ros::Subscription<geometry_msgs::msg::Twist>> cmd_sub_;
  std::mutex mutex_;
  std::optional<Planar> truth_;
  int commands_ = 0;
  double max_command_speed_ = 0.0;
};

TEST_F(InteropNodeSwap, OurSimDrivesWhereAForeignControllerCommands) {
  using std::chrono::seconds;
  // Both children are up: the sim publishes its true pose, the foreign controller has matched
  // our goal publisher and its /cmd_vel writer has matched our reader.
  ASSERT_TRUE(spinUntil(
      [&] {
        std::lock_guard<std::mutex> lock(mutex_);
        return truth_.has_value() && goal_pub_->matchedSubscriptions() > 0 && commands_ > 0;
      },
      seconds(15)))
      << "the sim or the foreign controller did not come up" << logs();

  // Without a goal the foreign controller commands zero, so the robot stays at the initial
  // pose of params/sim.yaml, (0, 0). 0.5 s of wall time is 2.5 s of sim time at factor 5.
  spinUntil([] { return false; }, std::chrono::milliseconds(500));
  const Planar before = *truth();
  EXPECT_LT(std::hypot(before.x, before.y), 0.05) << "the robot moved before any goal";
  {
    std::lock_guard<std::mutex> lock(mutex_);
    EXPECT_EQ(max_command_speed_, 0.0) << "the foreign controller moved without a goal";
  }

  // The goal, 2 m ahead and 1 m to the left: only the foreign controller can take the robot
  // there (our track_controller is not running).
  const double goal_x = 2.0, goal_y = 1.0;
  geometry_msgs::msg::PoseArray goal;
  goal.header().frame_id("odom");
  geometry_msgs::msg::Pose pose;
  pose.position().x(goal_x);
  pose.position().y(goal_y);
  pose.orientation().w(1.0);
  goal.poses().push_back(pose);
  goal_pub_->publish(goal);

  // Its tolerance is 0.1 m on the noisy /odom (σ = 1 cm); 0.25 m of true distance leaves room
  // for the noise and the actuator lag.
  const auto distance_to_goal = [&] {
    const Planar p = *truth();
    return std::hypot(p.x - goal_x, p.y - goal_y);
  };
  ASSERT_TRUE(spinUntil([&] { return distance_to_goal() < 0.25; }, seconds(20)))
      << "the robot did not reach the goal; distance " << distance_to_goal() << logs();

  // It stops there: after ARRIVED the foreign controller sends zero and the sim settles.
  ASSERT_TRUE(spinUntil(
      [&] { return readFile(controller_log_).find("ARRIVED") != std::string::npos; }, seconds(10)))
      << logs();
  spinUntil([] { return false; }, std::chrono::milliseconds(600));
  const Planar after = *truth();
  EXPECT_LT(after.speed, 0.05) << "the robot did not stop at the goal";
  EXPECT_LT(std::hypot(after.x - goal_x, after.y - goal_y), 0.25);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // The foreign controller's speed limit is 0.5 m/s; a command above it came from elsewhere.
    EXPECT_GT(max_command_speed_, 0.0);
    EXPECT_LE(max_command_speed_, 0.5 + 1e-9);
  }
  EXPECT_NE(readFile(controller_log_).find("GOAL 2.000 1.000"), std::string::npos) << logs();
}

}  // namespace
}  // namespace orchard_nav
