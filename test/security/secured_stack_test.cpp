// The whole stack secured: sim, perception, planner and track controller as separate
// processes, each in Enforce mode with its own enclave and the permissions
// params/security/policy.xml gives it (default DENY: a topic a node opens that its permissions
// lack makes it exit). The test side, enclave /test/mission, gives the planner the fault
// tests' task (a straight 6 m /plan) and reads the simulator's true pose; the run must end at
// the goal as the unsecured run does.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "child_process.hpp"
#include "keystores.hpp"
#include "nav_msgs/msg/OdometryPubSubTypes.h"
#include "nav_msgs/msg/PathPubSubTypes.h"
#include "straight_task.hpp"

namespace orchard_nav::test {
namespace {

using namespace std::chrono_literals;

std::vector<std::string> command(const std::string& name) {
  const std::string enclave = "/orchard_nav/" + name;
  if (name == "sim") {
    return {SIM_PATH,
            "--ros-args",
            "--params-file",
            PARAMS_DIR "/sim.yaml",
            "-p",
            "world_file:=" PARAMS_DIR "/worlds/open_field.yaml",
            "--enclave",
            enclave};
  }
  const std::string path = name == "perception" ? PERCEPTION_PATH
                           : name == "planner"  ? PLANNER_PATH
                                                : TRACK_CONTROLLER_PATH;
  return {path,        "--ros-args", "--params-file", PARAMS_DIR "/" + name + ".yaml",
          "--enclave", enclave};
}

TEST(SecuredStack, EveryNodeInItsEnclaveCompletesTheStraightTask) {
  const std::vector<std::string> env = {Keystores::lease().env(), "ROS_SECURITY_ENABLE=true",
                                        "ROS_SECURITY_STRATEGY=Enforce",
                                        "ROS_SECURITY_KEYSTORE=" + Keystores::robot().string()};
  std::map<std::string, std::unique_ptr<ChildProcess>> nodes;
  std::map<std::string, std::string> logs;
  for (const char* name : {"sim", "perception", "planner", "track_controller"}) {
    logs[name] = (Keystores::root() / (std::string("stack_") + name + ".log")).string();
    nodes[name] = std::make_unique<ChildProcess>(command(name), env, logs[name]);
  }
  const auto allLogs = [&] {
    std::string all;
    for (const auto& [name, path] : logs) all += "\n--- " + name + ":\n" + readFile(path);
    return all;
  };

  TestParticipant mission(Keystores::lease().id(),
                          Keystores::enclave(Keystores::robot(), "/test/mission").string());
  std::mutex mutex;
  std::optional<nav_msgs::msg::Odometry> truth;
  ASSERT_NE((mission.reader<nav_msgs::msg::OdometryPubSubType, nav_msgs::msg::Odometry>(
                "rt/sim/ground_truth",
                [&](const nav_msgs::msg::Odometry& m) {
                  std::lock_guard<std::mutex> lock(mutex);
                  truth = m;
                })),
            nullptr);
  dds::DataWriter* plan = mission.writer<nav_msgs::msg::PathPubSubType>("rt/plan", true);
  ASSERT_NE(plan, nullptr);
  nav_msgs::msg::Path path = straightTaskPath();
  plan->write(&path);

  // Done: at rest within 0.35 m of (6, 0) along the path and 0.1 m across (the fault tests'
  // criterion), within 90 s of wall time for ~6 m at the planner's speed plus the handshakes.
  bool done = false;
  for (auto end = std::chrono::steady_clock::now() + 90s;
       !done && std::chrono::steady_clock::now() < end; std::this_thread::sleep_for(200ms)) {
    for (auto& [name, node] : nodes) ASSERT_TRUE(node->running()) << name << allLogs();
    std::lock_guard<std::mutex> lock(mutex);
    if (!truth) continue;
    const auto& p = truth->pose().pose().position();
    const auto& v = truth->twist().twist().linear();
    done = std::abs(p.x() - 6.0) < 0.35 && std::abs(p.y()) < 0.1 && std::hypot(v.x(), v.y()) < 0.02;
  }
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_TRUE(truth.has_value()) << "no ground truth reached /test/mission" << allLogs();
  EXPECT_TRUE(done) << "robot at x=" << truth->pose().pose().position().x()
                    << " y=" << truth->pose().pose().position().y() << allLogs();
  for (const char* name : {"track_controller", "planner", "perception", "sim"}) {
    nodes.erase(name);
  }
}

}  // namespace
}  // namespace orchard_nav::test
