// An unauthenticated Cyclone DDS participant (orchard_nav_test_cyclone_intruder: another
// vendor, no security plugins) against the secured sim and track controller (Enforce, their
// enclaves): it discovers none of their ROS endpoints, gets no /odom, and its /cmd_vel and
// /waypoints leave the robot where it was. Positive control: the same program against the same
// nodes unsecured (on another leased domain) discovers them, reads /odom and moves the robot.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <memory>
#include <regex>
#include <thread>

#include "child_process.hpp"
#include "keystores.hpp"
#include "nav_msgs/msg/OdometryPubSubTypes.h"

namespace orchard_nav::test {
namespace {

using namespace std::chrono_literals;

/// The sim (open field, no LiDAR) and the track controller on `domain`; with `secured`, each in
/// Enforce mode in its enclave of the robot's keystore.
class Robot {
 public:
  Robot(int domain, bool secured, const std::string& tag) {
    std::vector<std::string> env = {"ROS_DOMAIN_ID=" + std::to_string(domain)};
    if (secured) {
      env.insert(env.end(), {"ROS_SECURITY_ENABLE=true", "ROS_SECURITY_STRATEGY=Enforce",
                             "ROS_SECURITY_KEYSTORE=" + Keystores::robot().string()});
    } else {
      env.push_back("ROS_SECURITY_ENABLE=false");
    }
    const auto enclave = [&](const std::string& name) {
      return secured ? std::vector<std::string>{"--enclave", "/orchard_nav/" + name}
                     : std::vector<std::string>{};
    };
    std::vector<std::string> sim = {SIM_PATH,
                                    "--ros-args",
                                    "--params-file",
                                    PARAMS_DIR "/sim.yaml",
                                    "-p",
                                    "world_file:=" PARAMS_DIR "/worlds/open_field.yaml",
                                    "-p",
                                    "lidar_enabled:=false"};
    std::vector<std::string> controller = {TRACK_CONTROLLER_PATH, "--ros-args", "--params-file",
                                           PARAMS_DIR "/track_controller.yaml"};
    for (auto* argv : {&sim, &controller}) {
      const auto extra = enclave(argv == &sim ? "sim" : "track_controller");
      argv->insert(argv->end(), extra.begin(), extra.end());
    }
    for (const auto& [name, argv] :
         {std::pair{"sim", sim}, std::pair{"track_controller", controller}}) {
      logs_[name] = (Keystores::root() / (tag + "_" + name + ".log")).string();
      nodes_.push_back(std::make_unique<ChildProcess>(argv, env, logs_[name]));
    }
  }
  bool running() const {
    for (const auto& n : nodes_) {
      if (!n->running()) return false;
    }
    return true;
  }
  std::string logs() const {
    std::string all;
    for (const auto& [name, path] : logs_) all += "\n--- " + name + ":\n" + readFile(path);
    return all;
  }

 private:
  std::map<std::string, std::string> logs_;
  std::vector<std::unique_ptr<ChildProcess>> nodes_;
};

struct IntruderReport {
  int status = -1;
  int ros_endpoints = -1;
  int odom = -1;
  double moved = -1.0;
  std::string output;
};

/// Runs the intruder for `seconds` on `domain` and parses its SUMMARY line.
IntruderReport runIntruder(int domain, int seconds, const std::string& tag) {
  const std::string log = (Keystores::root() / (tag + "_intruder.log")).string();
  ChildProcess intruder({CYCLONE_INTRUDER_PATH, std::to_string(seconds)},
                        {"ROS_DOMAIN_ID=" + std::to_string(domain)}, log);
  IntruderReport r;
  r.status = intruder.wait(std::chrono::seconds(seconds + 30));
  r.output = readFile(log);
  std::smatch m;
  static const std::regex summary(R"(SUMMARY ros_endpoints=(\d+) odom=(\d+) moved=([0-9.]+))");
  if (std::regex_search(r.output, m, summary)) {
    r.ros_endpoints = std::stoi(m[1]);
    r.odom = std::stoi(m[2]);
    r.moved = std::stod(m[3]);
  }
  return r;
}

TEST(SecuredGraph, UnauthenticatedCycloneParticipantSeesNothingAndCannotDrive) {
  // Positive control first: unsecured, the intruder sees the nodes, reads /odom, drives.
  DomainLease plain_domain;
  {
    Robot robot(plain_domain.id(), false, "cyclone_plain");
    const IntruderReport r = runIntruder(plain_domain.id(), 8, "cyclone_plain");
    ASSERT_EQ(r.status, 0) << r.output << robot.logs();
    EXPECT_GT(r.ros_endpoints, 0) << r.output;
    EXPECT_GT(r.odom, 0) << r.output;
    EXPECT_GT(r.moved, 0.3) << "the control: an unsecured robot should obey /cmd_vel\n"
                            << r.output << robot.logs();
    EXPECT_TRUE(robot.running()) << robot.logs();
  }

  Robot robot(Keystores::lease().id(), true, "cyclone_secured");
  // The robot's true pose, as a participant with credentials reads it.
  TestParticipant mission(Keystores::lease().id(),
                          Keystores::enclave(Keystores::robot(), "/test/mission").string());
  std::mutex mutex;
  std::optional<double> x0, x;
  ASSERT_NE((mission.reader<nav_msgs::msg::OdometryPubSubType, nav_msgs::msg::Odometry>(
                "rt/sim/ground_truth",
                [&](const nav_msgs::msg::Odometry& m) {
                  std::lock_guard<std::mutex> lock(mutex);
                  x = m.pose().pose().position().x();
                  if (!x0) x0 = x;
                })),
            nullptr);
  for (auto end = std::chrono::steady_clock::now() + 30s; std::chrono::steady_clock::now() < end;
       std::this_thread::sleep_for(100ms)) {
    std::lock_guard<std::mutex> lock(mutex);
    if (x0) break;
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    ASSERT_TRUE(x0.has_value()) << "no ground truth from the secured sim" << robot.logs();
  }
  const IntruderReport r = runIntruder(Keystores::lease().id(), 8, "cyclone_secured");
  ASSERT_EQ(r.status, 0) << r.output << robot.logs();
  EXPECT_EQ(r.ros_endpoints, 0) << "an unauthenticated Cyclone participant discovered:\n"
                                << r.output;
  EXPECT_EQ(r.odom, 0) << r.output;
  EXPECT_TRUE(robot.running()) << robot.logs();
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_NEAR(*x, *x0, 0.01) << "the robot moved on an unauthenticated Cyclone /cmd_vel or "
                                "/waypoints"
                             << robot.logs();
}

}  // namespace
}  // namespace orchard_nav::test
