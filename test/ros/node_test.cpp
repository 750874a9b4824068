// The node's name handling, logging format and parameter life cycle, without matching peers.
#include <gtest/gtest.h>

#include "child_process.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav::ros {
namespace {

namespace test = orchard_nav::test;

TEST(Logger, FormatsLinesAsRos2Does) {
  // rcutils' default: [SEVERITY] [seconds.nanoseconds] [logger name]: message
  EXPECT_EQ(Logger::format(LogLevel::kInfo, 1700000000123456789LL, "planner", "ready"),
            "[INFO] [1700000000.123456789] [planner]: ready");
  EXPECT_EQ(Logger::format(LogLevel::kWarn, 5, "robot1.planner", "x"),
            "[WARN] [0.000000005] [robot1.planner]: x");
}

TEST(Logger, ThrottlesPerKey) {
  Logger logger("t");
  EXPECT_TRUE(logger.logThrottled(LogLevel::kDebug, "a", std::chrono::hours(1), "first"));
  EXPECT_FALSE(logger.logThrottled(LogLevel::kDebug, "a", std::chrono::hours(1), "again"));
  EXPECT_TRUE(logger.logThrottled(LogLevel::kDebug, "b", std::chrono::hours(1), "other key"));
}

TEST(Node, AppliesNodeAndNamespaceRemapsAndResolvesNames) {
  Context context(ContextOptions{test::testDomainId(1), false, 1u << 20});
  const RosArgs args = parseRosArgs({"--ros-args", "-r", "__node:=left_planner", "-r",
                                     "__ns:=/robot1", "-r", "odom:=/state/odom"});
  Node node(context, NodeOptions{"planner", "/", args});
  EXPECT_EQ(node.name(), "left_planner");
  EXPECT_EQ(node.ns(), "/robot1");
  EXPECT_EQ(node.fullyQualifiedName(), "/robot1/left_planner");
  EXPECT_EQ(node.logger().name(), "robot1.left_planner");
  EXPECT_EQ(node.resolve("odom"), "/state/odom");
  EXPECT_EQ(node.resolve("cmd_vel"), "/robot1/cmd_vel");
  EXPECT_EQ(node.resolve("~/start"), "/robot1/left_planner/start");
}

TEST(Node, EndpointsNeedFinishedParametersAndUnknownKeysFail) {
  Context context(ContextOptions{test::testDomainId(2), false, 1u << 20});
  RosArgs args;
  args.params.push_back({"", "no_such_parameter", "1"});
  Node node(context, NodeOptions{"planner", "/", args});
  EXPECT_THROW(node.createPublisher<geometry_msgs::msg::Twist>("cmd_vel", Qos::defaults()),
               std::logic_error);
  EXPECT_THROW(node.finishParameters(), ParameterError);
}

TEST(Node, UseSimTimeIsDeclaredByEveryNode) {
  Context context(ContextOptions{test::testDomainId(3), false, 1u << 20});
  RosArgs args;
  args.params.push_back({"", "use_sim_time", "true"});
  Node node(context, NodeOptions{"planner", "/", args});
  node.finishParameters();
  EXPECT_TRUE(node.clock().isSimTime());
  EXPECT_FALSE(node.clock().started());  // no /clock yet: time 0, timers wait
}

TEST(Executor, TimersFireOnTheSystemClockAndStopWhenDestroyed) {
  Context context(ContextOptions{test::testDomainId(4), false, 1u << 20});
  Node node(context, NodeOptions{"timer_node", "/", {}});
  node.finishParameters();
  int fired = 0;
  auto timer = node.createTimer(std::chrono::milliseconds(10), [&] { ++fired; });
  EXPECT_TRUE(context.executor().spinUntil([&] { return fired >= 3; }, std::chrono::seconds(5)));
  timer.reset();
  const int after = fired;
  context.executor().spinUntil([] { return false; }, std::chrono::milliseconds(50));
  EXPECT_EQ(fired, after);
}

TEST(Context, RosDomainIdFromTheEnvironmentIsValidated) {
  EXPECT_EQ(resolveDomainId(7), 7);
  setenv("ROS_DOMAIN_ID", "42", 1);
  EXPECT_EQ(resolveDomainId(-1), 42);
  setenv("ROS_DOMAIN_ID", "banana", 1);
  EXPECT_THROW(resolveDomainId(-1), std::invalid_argument);
  setenv("ROS_DOMAIN_ID", "233", 1);
  EXPECT_THROW(resolveDomainId(-1), std::invalid_argument);
  unsetenv("ROS_DOMAIN_ID");
  EXPECT_EQ(resolveDomainId(-1), 0);
}

}  // namespace
}  // namespace orchard_nav::ros
