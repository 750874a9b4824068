// Message -> core conversions of the track_controller node, without DDS: good inputs give the
// expected core values, every kind of bad input is refused with a message saying what and where
// (the pose and stamp checks they share are tested in message_conversions_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "conversion_test_support.hpp"
#include "track_controller_conversions.hpp"

namespace orchard_nav::components::track_controller_conversions {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using test::expectRejected;

geometry_msgs::msg::PoseArray poseArray(int n) {
  geometry_msgs::msg::PoseArray a;
  for (int i = 0; i < n; ++i) a.poses().push_back(test::yawPose(1.0 * i, 0.0, 0.0));
  return a;
}

std_msgs::msg::Float32MultiArray speeds(std::vector<float> v) {
  std_msgs::msg::Float32MultiArray a;
  a.data(v);
  return a;
}

geometry_msgs::msg::PoseStamped stamped(double x, double y, std::int32_t sec, std::uint32_t ns) {
  geometry_msgs::msg::PoseStamped s;
  s.pose(test::yawPose(x, y, 0.0));
  s.header().stamp().sec(sec);
  s.header().stamp().nanosec(ns);
  return s;
}

TEST(TrackControllerConversions, OdometryUsesPosePose) {
  nav_msgs::msg::Odometry odom;
  odom.pose().pose(test::yawPose(3.0, 4.0, -M_PI / 4));
  const Pose2D p = poseFromOdometry(odom);
  EXPECT_DOUBLE_EQ(p.x, 3.0);
  EXPECT_DOUBLE_EQ(p.y, 4.0);
  EXPECT_NEAR(p.theta, -M_PI / 4, 1e-12);
  odom.pose().pose().position().y(kNaN);
  expectRejected([&] { poseFromOdometry(odom); }, "odometry pose: position.y");
}

TEST(TrackControllerConversions, WaypointsAndSpeedsMakeAMission) {
  const auto mission = missionFromWaypoints(poseArray(3), speeds({0.5f, 0.0f, 0.25f}), 100);
  ASSERT_EQ(mission.size(), 3u);
  EXPECT_DOUBLE_EQ(mission[1].pose.x, 1.0);
  EXPECT_DOUBLE_EQ(mission[1].speed, 0.0);  // 0 = pause there
  EXPECT_DOUBLE_EQ(mission[2].speed, 0.25);
  EXPECT_DOUBLE_EQ(mission.length(), 2.0);  // two 1 m segments
}

TEST(TrackControllerConversions, BadWaypointInputsAreRefused) {
  expectRejected(
      [] {
        missionFromWaypoints(poseArray(3), speeds({0.5f, 0.5f}), 100);
      },
      "3 poses but the speed array has 2");
  expectRejected([] { missionFromWaypoints(poseArray(0), speeds({}), 100); }, "empty");
  expectRejected([] { posesFromPoseArray(poseArray(11), 10); }, "more than max_waypoints = 10");
  expectRejected([] { speedsFromArray(speeds({0.5f, -0.1f}), 10); }, "speeds[1]");
  expectRejected([] { speedsFromArray(speeds({std::nanf("")}), 10); }, "speeds[0] is not finite");
  auto bad = poseArray(3);
  bad.poses()[2].orientation().w(0.5);
  expectRejected([&] { posesFromPoseArray(bad, 10); }, "poses[2]");
  auto duplicate = poseArray(2);
  duplicate.poses()[1] = duplicate.poses()[0];
  EXPECT_THROW(missionFromWaypoints(duplicate, speeds({0.5f, 0.5f}), 10), std::invalid_argument);
}

TEST(TrackControllerConversions, PathStampsGiveSpeeds) {
  // (0,0) at t = 10 s, (1,0) at 12 s, (3,0) at 13 s: speeds 1/2 = 0.5 and 2/1 = 2.0 m/s;
  // waypoint 0 takes the first segment's speed.
  nav_msgs::msg::Path path;
  path.poses().push_back(stamped(0, 0, 10, 0));
  path.poses().push_back(stamped(1, 0, 12, 0));
  path.poses().push_back(stamped(3, 0, 13, 0));
  const auto mission = missionFromPath(path, 100);
  ASSERT_EQ(mission.size(), 3u);
  EXPECT_NEAR(mission[0].speed, 0.5, 1e-12);
  EXPECT_NEAR(mission[1].speed, 0.5, 1e-12);
  EXPECT_NEAR(mission[2].speed, 2.0, 1e-12);
}

TEST(TrackControllerConversions, BadPathsAreRefused) {
  nav_msgs::msg::Path path;
  expectRejected([&] { missionFromPath(path, 100); }, "path is empty");
  path.poses().push_back(stamped(0, 0, 10, 0));
  path.poses().push_back(stamped(1, 0, 10, 0));  // same time as its predecessor
  EXPECT_THROW(missionFromPath(path, 100), std::invalid_argument);
  path.poses()[1] = stamped(kNaN, 0, 11, 0);
  expectRejected([&] { missionFromPath(path, 100); }, "poses[1]: position.x");
  path.poses()[1] = stamped(1, 0, 11, 2000000000u);
  expectRejected([&] { missionFromPath(path, 100); }, "poses[1]: stamp nanosec");
  path.poses()[1] = stamped(1, 0, 11, 0);
  expectRejected([&] { missionFromPath(path, 1); }, "more than max_waypoints = 1");
}

TEST(TrackControllerConversions, StatusJsonCarriesStateHoldAndFeasibility) {
  ControllerStatus status;
  status.state = controller::State::kGoto;
  status.target = 3;
  status.waypoints = 12;
  status.held = false;
  status.source = "/waypoints";
  for (std::size_t i : {5u, 7u, 9u}) {
    controller::FeasibilityIssue issue;
    issue.index = i;
    issue.reason = controller::FeasibilityReason::kTurnTooTight;
    issue.message = "R = 0.05 m";
    status.report.issues.push_back(issue);
  }
  const auto j = nlohmann::json::parse(statusJson(status, 2));
  EXPECT_EQ(j.at("state"), "goto");
  EXPECT_EQ(j.at("target"), 3);
  EXPECT_EQ(j.at("waypoints"), 12);
  EXPECT_EQ(j.at("held"), false);
  EXPECT_EQ(j.at("source"), "/waypoints");
  EXPECT_EQ(j.at("feasible"), false);
  ASSERT_EQ(j.at("issues").size(), 2u);  // capped
  EXPECT_EQ(j.at("issues_total"), 3);
  EXPECT_EQ(j.at("issues")[1].at("index"), 7);
  EXPECT_EQ(j.at("issues")[1].at("reason"), "turn_too_tight");
  EXPECT_EQ(j.at("issues")[1].at("message"), "R = 0.05 m");

  const auto idle = nlohmann::json::parse(statusJson(ControllerStatus{}));
  EXPECT_EQ(idle.at("state"), "idle");
  EXPECT_EQ(idle.at("feasible"), true);
  EXPECT_TRUE(idle.at("issues").empty());
}

TEST(TrackControllerConversions, TwistCarriesVAndOmegaOnly) {
  const auto t = twistFromCommand(0.6, -0.3);
  EXPECT_EQ(t.linear().x(), 0.6);
  EXPECT_EQ(t.angular().z(), -0.3);
  EXPECT_EQ(t.linear().y(), 0.0);
  EXPECT_EQ(t.linear().z(), 0.0);
  EXPECT_EQ(t.angular().x(), 0.0);
  EXPECT_EQ(t.angular().y(), 0.0);
}

}  // namespace
}  // namespace orchard_nav::components::track_controller_conversions
