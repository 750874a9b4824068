// The built orchard_nav_track_controller executable as a child process: SIGTERM while driving
// gives a zero Twist before a clean exit, and bad parameters give exit code 2 before anything
// reaches the wire.
#include <gtest/gtest.h>

#include <signal.h>
#include <stdlib.h>

#include <fstream>

#include "child_process.hpp"
#include "track_controller_harness.hpp"

namespace orchard_nav {
namespace {

using std::chrono::milliseconds;

std::string tempFile(const std::string& name, const std::string& text) {
  std::string dir = ::testing::TempDir() + "track_controller_XXXXXX";
  if (mkdtemp(dir.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(TrackControllerProcessTest, SigtermWhileDrivingPublishesAZeroTwistThenExitsCleanly) {
  const int domain = test::testDomainId(41);
  test::ChildProcess child({TRACK_CONTROLLER_PATH}, {"ROS_DOMAIN_ID=" + std::to_string(domain)});
  test::Tester tester(domain);
  ASSERT_TRUE(tester.waitForController(std::chrono::seconds(15)));
  tester.sendWaypoints(5, 0.5f);
  ASSERT_TRUE(tester.waitForMotion(milliseconds(5000))) << "the node should drive the waypoints";

  tester.twists.clear();
  child.signal(SIGTERM);
  int status = -1;
  tester.waitFor(
      [&] {
        status = child.wait(milliseconds(0));
        return status >= 0;
      },
      std::chrono::seconds(10));
  EXPECT_EQ(status, 0) << "the node should exit cleanly on SIGTERM";
  // The last command before it left is a zero Twist (odometry stayed fresh, so only the
  // shutdown path publishes one).
  tester.spinFor(milliseconds(200));
  ASSERT_FALSE(tester.twists.empty());
  EXPECT_TRUE(test::Tester::isZero(tester.twists.back()));
}

TEST(TrackControllerProcessTest, UnknownParameterKeyExitsWithCode2) {
  const std::string file = tempFile("bad.yaml",
                                    "track_controller:\n"
                                    "  ros__parameters:\n"
                                    "    v_nom: 0.5\n"
                                    "    no_such_parameter: 1\n");
  test::ChildProcess child({TRACK_CONTROLLER_PATH, "--ros-args", "--params-file", file},
                           {"ROS_DOMAIN_ID=" + std::to_string(test::testDomainId(42))});
  EXPECT_EQ(child.wait(std::chrono::seconds(10)), 2);
}

TEST(TrackControllerProcessTest, InconsistentParametersExitWithCode2) {
  // v_min 0.9 > v_nom 0.6: each is in its own range, Parameters::validate() refuses the pair.
  test::ChildProcess child({TRACK_CONTROLLER_PATH, "--ros-args", "-p", "v_min:=0.9"},
                           {"ROS_DOMAIN_ID=" + std::to_string(test::testDomainId(43))});
  EXPECT_EQ(child.wait(std::chrono::seconds(10)), 2);
}

TEST(TrackControllerProcessTest, ShippedParameterFileIsAccepted) {
  // params/track_controller.yaml lists every parameter: a node that starts with it (and is
  // still running after 1 s) accepted every key and value.
  test::ChildProcess child({TRACK_CONTROLLER_PATH, "--ros-args", "--params-file", PARAMS_FILE},
                           {"ROS_DOMAIN_ID=" + std::to_string(test::testDomainId(44))});
  EXPECT_EQ(child.wait(milliseconds(1000)), -1) << "the node exited on the shipped parameters";
  EXPECT_EQ(child.stop(), 0);
}

}  // namespace
}  // namespace orchard_nav
