// A mission from a volatile publisher of another DDS vendor moves the robot: our sim and our
// track_controller, and a Cyclone DDS program (volatile_mission.c) that writes /waypoints and
// /waypoint_speeds once on volatile writers, as `ros2 topic pub` or a plain rclcpp node does.
// Before issue 14 the controller's readers were transient local and never matched them.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <mutex>
#include <optional>

#include "child_process.hpp"
#include "domain_lease.hpp"
#include "orchard_nav/ros/messages.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(InteropVolatileMission, AVolatilePoseArrayFromCycloneMovesTheSimulatedRobot) {
  using std::chrono::seconds;
  test::DomainLease lease;
  const std::vector<std::string> env{lease.env()};
  const std::string tmp = ::testing::TempDir();
  const std::string sim_log = tmp + "volatile_mission_sim.log";
  const std::string controller_log = tmp + "volatile_mission_controller.log";
  const std::string mission_log = tmp + "volatile_mission_cyclone.log";
  const auto logs = [&] {
    return "\n--- sim:\n" + readFile(sim_log) + "\n--- track_controller:\n" +
           readFile(controller_log) + "\n--- volatile_mission:\n" + readFile(mission_log);
  };

  ros::Context context(ros::ContextOptions{lease.id(), false, 1u << 20});
  ros::Node node(context, ros::NodeOptions{"volatile_mission_test", "/", {}});
  node.finishParameters();
  std::mutex mutex;
  std::optional<double> x, y;
  auto truth = node.createSubscription<nav_msgs::msg::Odometry>(
      "/sim/ground_truth", ros::Qos::bestEffortLatest(),
      [&](const std::shared_ptr<const nav_msgs::msg::Odometry>& m) {
        std::lock_guard<std::mutex> lock(mutex);
        x = m->pose().pose().position().x();
        y = m->pose().pose().position().y();
      });
  const auto position = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return std::make_pair(x.value_or(NAN), y.value_or(NAN));
  };

  test::ChildProcess sim({SIM_PATH, "--ros-args", "--params-file", PARAMS_DIR "/sim.yaml", "-p",
                          "world_file:=" PARAMS_DIR "/worlds/open_field.yaml", "-p",
                          "lidar_enabled:=false", "-p", "real_time_factor:=5"},
                         env, sim_log);
  test::ChildProcess controller(
      {TRACK_CONTROLLER_PATH, "--ros-args", "--params-file", PARAMS_DIR "/track_controller.yaml"},
      env, controller_log);
  ASSERT_TRUE(
      context.executor().spinUntil([&] { return !std::isnan(position().first); }, seconds(15)))
      << "no ground truth from the sim" << logs();
  const auto start = position();
  EXPECT_LT(std::hypot(start.first, start.second), 0.05) << "the robot moved before a mission";

  test::ChildProcess mission({VOLATILE_MISSION_PATH, "2.0", "0.0", "0.5"}, env, mission_log);
  ASSERT_TRUE(context.executor().spinUntil(
      [&] { return readFile(mission_log).find("SENT") != std::string::npos; }, seconds(30)))
      << "the volatile writers never matched the controller's readers" << logs();
  // 2.5 m at up to 0.5 m/s is ≥ 5 s of sim time, 1 s of wall time at factor 5; generous bound.
  ASSERT_TRUE(context.executor().spinUntil([&] { return position().first > 1.5; }, seconds(30)))
      << "the robot did not follow the volatile mission; x = " << position().first << logs();
  EXPECT_LT(std::abs(position().second), 0.3) << logs();
  EXPECT_EQ(mission.stop(), 0) << logs();
  EXPECT_EQ(controller.stop(), 0) << logs();
  EXPECT_EQ(sim.stop(), 0) << logs();
}

}  // namespace
}  // namespace orchard_nav
