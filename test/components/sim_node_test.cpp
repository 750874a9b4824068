// The sim node over DDS in one process: the component on its own Context (its executor on a
// thread), a tester node on a second Context on the same test domain. One run covers the
// clock, odometry, the cloud layout, non-finite commands, driving and the cmd_vel watchdog.
// Wall-clock limits below only bound the waiting; every assertion is on sim-time data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "message_conversions.hpp"
#include "orchard_nav/components/sim_component.hpp"

namespace orchard_nav::components {
namespace {

using std::chrono::seconds;

struct Sample {
  double stamp = 0.0;
  double x = 0.0;
  double y = 0.0;
  double vx = 0.0;
};

class SimNodeTest : public ::testing::Test {
 protected:
  void SetUp() override {}
  void start(std::vector<std::string> ros_args) {
    const int domain = test::testDomainId(41);
    sim_context_ = std::make_unique<ros::Context>(ros::ContextOptions{domain, false, 8u << 20});
    ros_args.insert(ros_args.begin(), "--ros-args");
    const ros::RosArgs args = ros::parseRosArgs(ros_args);
    sim_ = std::make_unique<SimComponent>(*sim_context_, ros::NodeOptions{"sim", "/", args});
    sim_thread_ = std::thread([this] { sim_context_->executor().spin(); });

    context_ = std::make_unique<ros::Context>(ros::ContextOptions{domain, false, 8u << 20});
    node_ = std::make_unique<ros::Node>(*context_, ros::NodeOptions{"tester", "/", {}});
    node_->finishParameters();
  }
  void TearDown() override {
    if (sim_context_) sim_context_->executor().shutdown();
    if (sim_thread_.joinable()) sim_thread_.join();
    node_.reset();
    context_.reset();
    sim_.reset();
    sim_context_.reset();
  }
  bool spinUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
    return context_->executor().spinUntil(done, timeout);
  }

  std::unique_ptr<ros::Context> sim_context_;
  std::unique_ptr<SimComponent> sim_;
  std::thread sim_thread_;
  std::unique_ptr<ros::Context> context_;
  std::unique_ptr<ros::Node> node_;
};

TEST_F(SimNodeTest, PublishesSimTimeDataAndFollowsCmdVel) {
  start({"-p", "real_time_factor:=5.0", "-p", "lidar_enabled:=true", "-p", "lidar_columns:=1024",
         "-p", "cmd_timeout:=0.5"});
  std::vector<double> clocks;
  std::vector<double> odom_stamps;
  std::vector<Sample> truth;
  std::shared_ptr<const sensor_msgs::msg::PointCloud2> cloud;
  auto clock_sub = node_->createSubscription<rosgraph_msgs::msg::Clock>(
      "/clock", ros::Qos::bestEffortLatest(),
      [&](const auto& m) { clocks.push_back(msg_conv::toSeconds(m->clock())); });
  auto odom_sub = node_->createSubscription<nav_msgs::msg::Odometry>(
      "/odom", ros::Qos::defaults(10), [&](const auto& m) {
        EXPECT_EQ(m->header().frame_id(), "odom");
        EXPECT_EQ(m->child_frame_id(), "base_link");
        odom_stamps.push_back(msg_conv::toSeconds(m->header().stamp()));
      });
  auto truth_sub = node_->createSubscription<nav_msgs::msg::Odometry>(
      "/sim/ground_truth", ros::Qos::defaults(10), [&](const auto& m) {
        truth.push_back({msg_conv::toSeconds(m->header().stamp()), m->pose().pose().position().x(),
                         m->pose().pose().position().y(), m->twist().twist().linear().x()});
      });
  auto cloud_sub = node_->createSubscription<sensor_msgs::msg::PointCloud2>(
      "/ouster/points", ros::Qos::sensorData(), [&](const auto& m) { cloud = m; });
  auto cmd_pub =
      node_->createPublisher<geometry_msgs::msg::Twist>("/cmd_vel", ros::Qos::defaults());
  const auto latest = [&] { return truth.empty() ? -1.0 : truth.back().stamp; };

  // 1. Clock, odometry and a cloud arrive, all on sim time.
  ASSERT_TRUE(spinUntil(
      [&] {
        return cloud && clocks.size() > 5 && !odom_stamps.empty() && latest() > 0.5 &&
               cmd_pub->matchedSubscriptions() > 0;
      },
      std::chrono::seconds(10)))
      << "clock " << clocks.size() << ", odom " << odom_stamps.size() << ", cloud " << !!cloud;
  for (std::size_t i = 1; i < clocks.size(); ++i) EXPECT_GT(clocks[i], clocks[i - 1]);
  // Sim time starts at 0: a wall-clock stamp (~1.7e9 s) would fail this by far.
  EXPECT_LT(odom_stamps.back(), 100.0);
  EXPECT_LT(odom_stamps.back(), clocks.back() + 0.05);  // /clock goes out before the data
  EXPECT_EQ(cloud->height(), 64u);
  EXPECT_EQ(cloud->width(), 1024u);
  EXPECT_EQ(cloud->header().frame_id(), "os_sensor");
  EXPECT_EQ(cloud->data().size(), 64u * 1024u * cloud->point_step());
  std::vector<std::string> names;
  for (const auto& f : cloud->fields()) names.push_back(f.name());
  for (const char* required : {"x", "y", "z", "intensity", "ring"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), required), names.end()) << required;
  }
  EXPECT_LT(msg_conv::toSeconds(cloud->header().stamp()), 100.0);

  // 2. No cmd_vel yet: at rest at the initial pose (the vehicle is exact without a command).
  EXPECT_EQ(truth.back().x, 0.0);
  EXPECT_EQ(truth.back().y, 0.0);

  // 3. Non-finite commands are rejected: the robot does not move.
  geometry_msgs::msg::Twist bad;
  bad.linear().x(std::numeric_limits<double>::quiet_NaN());
  bad.angular().z(0.1);
  geometry_msgs::msg::Twist infinite;
  infinite.linear().x(std::numeric_limits<double>::infinity());
  const double bad_start = latest();
  {
    auto timer = node_->createTimer(std::chrono::milliseconds(20), [&] {
      cmd_pub->publish(bad);
      cmd_pub->publish(infinite);
    });
    ASSERT_TRUE(spinUntil([&] { return latest() > bad_start + 1.0; }, seconds(10)));
  }
  EXPECT_EQ(truth.back().x, 0.0);
  EXPECT_EQ(truth.back().vx, 0.0);

  // 4. v = 0.5 m/s: once the lag (τ_v = 0.15 s) has settled, the true speed is
  //    (1 − longitudinal_slip)·v = 0.97 · 0.5 = 0.485 m/s, so x grows by ≈ 0.485 m per second.
  geometry_msgs::msg::Twist forward;
  forward.linear().x(0.5);
  const double drive_start = latest();
  {
    auto timer =
        node_->createTimer(std::chrono::milliseconds(20), [&] { cmd_pub->publish(forward); });
    ASSERT_TRUE(spinUntil([&] { return latest() > drive_start + 3.0; }, seconds(15)));
  }
  const auto at = [&](double t) {
    for (const Sample& s : truth) {
      if (s.stamp >= t) return s;
    }
    return truth.back();
  };
  const Sample a = at(drive_start + 1.5);
  const Sample b = at(drive_start + 2.5);
  ASSERT_GT(b.stamp, a.stamp);
  const double speed = (b.x - a.x) / (b.stamp - a.stamp);
  EXPECT_NEAR(speed, 0.485, 0.03) << "from x " << a.x << " at " << a.stamp << " to " << b.x
                                  << " at " << b.stamp;
  EXPECT_NEAR(b.y, 0.0, 0.01);  // straight ahead: no yaw command

  // 5. No cmd_vel any more: after cmd_timeout (0.5 s) the command is zero and the robot stops
  //    (the lag decays e^(−t/0.15 s): 1.5 s later |v| < 0.5·e^(−6) ≈ 1.2e-3 m/s).
  const double stop_start = latest();
  ASSERT_TRUE(spinUntil([&] { return latest() > stop_start + 3.0; }, seconds(15)));
  const Sample c = at(stop_start + 2.5);
  const Sample d = truth.back();
  EXPECT_LT(std::abs(d.vx), 2e-3);
  EXPECT_LT(std::abs(d.x - c.x), 2e-3) << "still moving after the watchdog";
  EXPECT_GT(d.x, b.x);  // it did drive on until the watchdog fired

  sim_context_->executor().shutdown();
  sim_thread_.join();
  EXPECT_GT(sim_->rejectedCommands(), 0u);
  EXPECT_EQ(sim_->settings().lidar_columns, 1024);
}

TEST_F(SimNodeTest, ReportsTheFirstContactOnALatchedTopic) {
  // A 0.4 m box centred 1.5 m ahead: the 1.2 m footprint (front at x = 0.6) touches its face
  // at x = 1.3 after 0.7 m of travel.
  const std::string world = "/tmp/orchard_nav_sim_node_world_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(world) << "world: {rows: {count: 0}, boxes: [{name: crate, x: 1.5, y: 0.0, "
                          "length: 0.4, width: 0.4}]}\n";
  start(
      {"-p", "world_file:=" + world, "-p", "lidar_enabled:=false", "-p", "real_time_factor:=20.0"});
  auto cmd_pub =
      node_->createPublisher<geometry_msgs::msg::Twist>("/cmd_vel", ros::Qos::defaults());
  geometry_msgs::msg::Twist forward;
  forward.linear().x(0.5);
  auto timer =
      node_->createTimer(std::chrono::milliseconds(10), [&] { cmd_pub->publish(forward); });
  // Subscribed late on purpose: transient local hands the stored sample to a late joiner.
  std::shared_ptr<ros::Subscription<geometry_msgs::msg::PoseStamped>> collision_sub;
  std::shared_ptr<const geometry_msgs::msg::PoseStamped> contact;
  ASSERT_TRUE(spinUntil([&] { return cmd_pub->matchedSubscriptions() > 0; }, seconds(10)));
  spinUntil([] { return false; }, std::chrono::milliseconds(1500));
  collision_sub = node_->createSubscription<geometry_msgs::msg::PoseStamped>(
      "/sim/collision", ros::Qos::latched(), [&](const auto& m) { contact = m; });
  ASSERT_TRUE(spinUntil([&] { return contact != nullptr; }, seconds(10)));
  std::remove(world.c_str());
  EXPECT_EQ(contact->header().frame_id(), "odom");
  // base_link at first contact: front 0.6 m ahead of it touches x = 1.3 → x ≈ 0.7 (one 10 ms
  // step at ≤ 0.5 m/s overshoots by ≤ 5 mm).
  EXPECT_NEAR(contact->pose().position().x(), 0.7, 0.01);
  EXPECT_GT(msg_conv::toSeconds(contact->header().stamp()), 1.0);
}

}  // namespace
}  // namespace orchard_nav::components
