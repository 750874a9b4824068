// Faults over DDS with the simulator (issue 8): kill -9 of the planner, of perception and of
// the odometry source during a run, SIGTERM to the track controller, and a node started with a
// bad parameter file. Every node is a separate process (stack_harness.hpp); times are taken
// where the test node receives /cmd_vel and compared with the instant the signal was sent.
#include <gtest/gtest.h>

#include <signal.h>

#include <fstream>

#include "stack_harness.hpp"

namespace orchard_nav {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using test::Clock;
using test::secondsBetween;
using test::Stack;

class FaultTest : public ::testing::Test {
 protected:
  void SetUp() override {
    stack_.startAll();
    stack_.publishTask();
    ASSERT_TRUE(stack_.waitForDriving(seconds(30)))
        << "the stack did not start driving" << stack_.logs();
    // Drive a little so that the fault hits a robot at cruising speed.
    stack_.spinFor(milliseconds(1000));
  }

  /// After a fault at `fault`: the robot rests (true speed) within `timeout`, and every command
  /// received from then on for 1 s keeps it at rest.
  void expectRobotStops(Clock::time_point fault, seconds timeout) {
    ASSERT_TRUE(stack_.spinUntil([&] { return stack_.truthResting(); }, timeout))
        << "the simulated robot did not stop; speed "
        << (stack_.truth() ? stack_.truth()->speed : -1.0) << stack_.logs();
    const auto rested = Clock::now();
    stack_.spinFor(milliseconds(1000));
    EXPECT_TRUE(stack_.allStoppedBetween(rested, Clock::now(), 1e-3))
        << "a command moved the robot after the fault at t+" << secondsBetween(fault, rested);
    EXPECT_TRUE(stack_.truthResting());
  }

  /// After the failed node is back: the robot drives again and completes the run.
  void expectRunCompletes() {
    ASSERT_TRUE(stack_.spinUntil([&] { return stack_.truthMovingFaster(0.2); }, seconds(30)))
        << "the robot did not resume" << stack_.logs();
    const bool complete = stack_.spinUntil([&] { return stack_.runComplete(); }, seconds(40));
    if (const auto t = stack_.truth()) {
      std::printf("run ended at x %.2f y %.2f (task end x %.1f y 0)\n", t->x, t->y, Stack::kGoalX);
    }
    ASSERT_TRUE(complete) << "the run did not complete; at x "
                          << (stack_.truth() ? stack_.truth()->x : -1.0) << " y "
                          << (stack_.truth() ? stack_.truth()->y : -1.0) << " speed "
                          << (stack_.truth() ? stack_.truth()->speed : -1.0) << stack_.logs();
  }

  Stack stack_;
};

TEST_F(FaultTest, KilledPlannerStopsTheRobotWithin300msAndARestartCompletesTheRun) {
  const auto killed = stack_.kill("planner");
  // plan_timeout 0.2 s (params/track_controller.yaml) + the controller's 20 ms watchdog.
  ASSERT_TRUE(
      stack_.spinUntil([&] { return stack_.firstZeroAfter(killed).has_value(); }, seconds(5)))
      << "no zero Twist after the planner died" << stack_.logs();
  const double delay = secondsBetween(killed, stack_.firstZeroAfter(killed)->at);
  RecordProperty("zero_twist_after_planner_kill_s", std::to_string(delay));
  std::printf("planner kill -9 -> first zero Twist received after %.3f s\n", delay);
  EXPECT_LE(delay, 0.3) << stack_.logs();
  expectRobotStops(killed, seconds(5));
  EXPECT_NE(test::readFile(stack_.logPath("track_controller")).find("local_plan is"),
            std::string::npos)
      << "the controller did not say why it stopped";

  stack_.start("planner");
  expectRunCompletes();
}

TEST_F(FaultTest, KilledPerceptionStopsTheRobotWithin300msAndARestartCompletesTheRun) {
  const auto killed = stack_.kill("perception");
  // cloud_timeout 0.25 s (params/planner.yaml) + the planner's 20 ms watchdog; the holding plan
  // makes the controller publish a zero Twist on reception (control_on_plan).
  ASSERT_TRUE(
      stack_.spinUntil([&] { return stack_.firstZeroAfter(killed).has_value(); }, seconds(5)))
      << "no zero Twist after perception died" << stack_.logs();
  const double delay = secondsBetween(killed, stack_.firstZeroAfter(killed)->at);
  RecordProperty("zero_twist_after_perception_kill_s", std::to_string(delay));
  std::printf("perception kill -9 -> first zero Twist received after %.3f s\n", delay);
  EXPECT_LE(delay, 0.3) << stack_.logs();
  expectRobotStops(killed, seconds(5));
  EXPECT_NE(test::readFile(stack_.logPath("planner")).find("stopping plan"), std::string::npos)
      << "the planner did not publish a stopping plan" << stack_.logs();
  EXPECT_NE(test::readFile(stack_.logPath("planner")).find("obstacle_points is"), std::string::npos)
      << "the planner did not name the stale cloud" << stack_.logs();
  EXPECT_TRUE(stack_.child("planner").running());
  EXPECT_TRUE(stack_.child("track_controller").running());

  stack_.start("perception");
  expectRunCompletes();
}

TEST_F(FaultTest, KilledOdometryStopsTheRobotWithin300msAndARestartCompletesTheRun) {
  const auto killed = stack_.kill("odom_relay");
  // odom_timeout 0.2 s (params/track_controller.yaml) + the controller's 20 ms watchdog.
  ASSERT_TRUE(
      stack_.spinUntil([&] { return stack_.firstZeroAfter(killed).has_value(); }, seconds(5)))
      << "no zero Twist after the odometry died" << stack_.logs();
  const double delay = secondsBetween(killed, stack_.firstZeroAfter(killed)->at);
  RecordProperty("zero_twist_after_odometry_kill_s", std::to_string(delay));
  std::printf("odometry kill -9 -> first zero Twist received after %.3f s\n", delay);
  EXPECT_LE(delay, 0.3) << stack_.logs();
  expectRobotStops(killed, seconds(5));

  stack_.start("odom_relay");
  expectRunCompletes();
}

TEST_F(FaultTest, SigtermToTheControllerPutsAZeroTwistOnTheWireBeforeItExits) {
  ASSERT_TRUE(stack_.commandedMoving());
  const auto signalled = Clock::now();
  stack_.child("track_controller").signal(SIGTERM);
  int status = -1;
  stack_.spinUntil(
      [&] {
        status = stack_.child("track_controller").wait(milliseconds(0));
        return status >= 0;
      },
      seconds(10));
  const auto exited = Clock::now();
  EXPECT_EQ(status, 0) << "the controller should exit cleanly on SIGTERM" << stack_.logs();
  stack_.spinFor(milliseconds(300));  // let the last samples in flight arrive
  const auto zero = stack_.firstZeroAfter(signalled);
  ASSERT_TRUE(zero.has_value()) << "no zero Twist after SIGTERM" << stack_.logs();
  EXPECT_LE(zero->at, exited) << "the zero Twist arrived only after the process had exited";
  const auto all = stack_.twists();
  ASSERT_FALSE(all.empty());
  EXPECT_TRUE(all.back().zero) << "the last command on the wire moves the robot";
  // The sim's chassis watchdog would stop it too, but the zero command comes first.
  ASSERT_TRUE(stack_.spinUntil([&] { return stack_.truthResting(); }, seconds(5)));
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST_F(FaultTest, ANodeWithABadParameterFileExitsNamingFileKeyAndExpectationWhileTheRestRun) {
  struct Case {
    std::string node, key, text, expected;
  };
  const std::vector<Case> cases = {
      {"planner", "rate_hz", "    rate_hz: \"fast\"\n", "expected double in (0, 100], got string"},
      {"perception", "voxel_size", "    voxel_size: 50.0\n",
       "expected double in [0.02, 2], got 50"},
      {"track_controller", "plan_timeout", "    plan_timeout: [1, 2]\n",
       "expected double in [0.001, 60], got integer array"},
      {"sim", "lidar_columns", "    lidar_columns: true\n",
       "expected integer in [1024, 2048], got bool"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.node);
    const std::string file =
        writeFile("bad_" + c.node + "_" + std::to_string(stack_.domain()) + ".yaml",
                  c.node + ":\n  ros__parameters:\n" + c.text);
    const std::string log = stack_.logPath("bad_" + c.node);
    const std::vector<std::string> argv = {Stack::command(c.node).front(), "--ros-args",
                                           "--params-file", file};
    test::ChildProcess bad(argv, {"ROS_DOMAIN_ID=" + std::to_string(stack_.domain())}, log);
    EXPECT_EQ(bad.wait(seconds(15)), 2);
    const std::string output = test::readFile(log);
    EXPECT_NE(output.find(file), std::string::npos) << "the message does not name the file:\n"
                                                    << output;
    EXPECT_NE(output.find(c.key), std::string::npos) << "the message does not name the key:\n"
                                                     << output;
    EXPECT_NE(output.find("expected"), std::string::npos) << "no expectation stated:\n" << output;
    EXPECT_NE(output.find(c.expected), std::string::npos) << output;
  }
  for (const char* name : {"sim", "odom_relay", "perception", "planner", "track_controller"}) {
    EXPECT_TRUE(stack_.child(name).running()) << name << " died" << stack_.logs();
  }
  stack_.spinFor(milliseconds(500));
  EXPECT_TRUE(stack_.commandedMoving()) << "the run stopped while the bad nodes came and went";
}

}  // namespace
}  // namespace orchard_nav
