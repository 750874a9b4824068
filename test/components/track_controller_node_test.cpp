// The track_controller component over DDS in one process: the component on its own Context,
// spun on a background thread, and the tester node on a second Context (two participants on a
// per-run test domain, so everything crosses the wire as between two processes).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <thread>

#include "child_process.hpp"
#include "orchard_nav/components/track_controller_component.hpp"
#include "track_controller_harness.hpp"

namespace orchard_nav {
namespace {

using std::chrono::milliseconds;
using test::Tester;
constexpr int kStart = 0, kStop = 1, kReset = 2;

class TrackControllerNodeTest : public ::testing::Test {
 protected:
  void start(int offset, const std::vector<std::string>& ros_args = {},
             const geometry_msgs::msg::Pose& odometry = test::planarPose(0.0, 0.0)) {
    const int domain = test::testDomainId(offset);
    controller_context_ =
        std::make_unique<ros::Context>(ros::ContextOptions{domain, false, 1u << 20});
    std::vector<std::string> args{"--ros-args"};
    args.insert(args.end(), ros_args.begin(), ros_args.end());
    component_ = std::make_unique<components::TrackControllerComponent>(
        *controller_context_, ros::NodeOptions{"track_controller", "/", ros::parseRosArgs(args)});
    spinner_ = std::thread([this] { controller_context_->executor().spin(); });
    tester_ = std::make_unique<Tester>(domain, odometry);
    ASSERT_TRUE(tester_->waitForController(std::chrono::seconds(15)))
        << "the controller's endpoints did not match the tester's";
  }
  void TearDown() override {
    if (controller_context_) controller_context_->executor().shutdown();
    if (spinner_.joinable()) spinner_.join();
    tester_.reset();
    component_.reset();
    controller_context_.reset();
  }

  std::unique_ptr<ros::Context> controller_context_;
  std::unique_ptr<components::TrackControllerComponent> component_;
  std::thread spinner_;
  std::unique_ptr<Tester> tester_;
};

TEST_F(TrackControllerNodeTest, TriggerServicesStopStartAndReset) {
  start(31);
  tester_->sendWaypoints(5, 0.5f);
  ASSERT_TRUE(tester_->waitForMotion(milliseconds(5000)))
      << "waypoints ahead should move the robot";

  const auto stopped = tester_->call(kStop);
  ASSERT_TRUE(stopped.has_value());
  EXPECT_TRUE(stopped->success()) << stopped->message();
  // The first command may have been on its way before the stop; the next three are zero.
  auto after = tester_->nextTwists(4);
  ASSERT_EQ(after.size(), 4u);
  for (std::size_t i = 1; i < after.size(); ++i) EXPECT_TRUE(Tester::isZero(after[i])) << i;

  const auto started = tester_->call(kStart);
  ASSERT_TRUE(started.has_value());
  EXPECT_TRUE(started->success()) << started->message();
  EXPECT_TRUE(tester_->waitForMotion(milliseconds(2000))) << "start should drive the mission again";

  const auto reset = tester_->call(kReset);
  ASSERT_TRUE(reset.has_value());
  EXPECT_TRUE(reset->success()) << reset->message();
  after = tester_->nextTwists(4);
  ASSERT_EQ(after.size(), 4u);
  for (std::size_t i = 1; i < after.size(); ++i) EXPECT_TRUE(Tester::isZero(after[i])) << i;

  // Nothing left to drive: start is refused, with a reason.
  const auto refused = tester_->call(kStart);
  ASSERT_TRUE(refused.has_value());
  EXPECT_FALSE(refused->success());
  EXPECT_FALSE(refused->message().empty());
  for (const auto& t : tester_->nextTwists(3)) EXPECT_TRUE(Tester::isZero(t));
}

TEST_F(TrackControllerNodeTest, StaleOdometryStopsTheRobot) {
  start(32);
  tester_->sendWaypoints(5, 0.5f);
  ASSERT_TRUE(tester_->waitForMotion(milliseconds(5000)));
  tester_->publish_odom = false;
  const auto stale_since = std::chrono::steady_clock::now();
  tester_->twists.clear();
  ASSERT_TRUE(tester_->waitFor(
      [&] { return !tester_->twists.empty() && Tester::isZero(tester_->twists.back()); },
      milliseconds(3000)));
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - stale_since).count();
  // odom_timeout 0.2 s + the 20 ms watchdog, plus the last odometry's 50 ms interval and
  // delivery/scheduling slack; a stop only at the next 10 Hz tick could take 0.1 s more.
  EXPECT_GE(waited, 0.2 - 0.05);
  EXPECT_LT(waited, 0.2 + 0.02 + 0.05 + 0.25);
  for (const auto& t : tester_->nextTwists(3)) EXPECT_TRUE(Tester::isZero(t));
  // Fresh odometry again: it drives on.
  tester_->publish_odom = true;
  EXPECT_TRUE(tester_->waitForMotion(milliseconds(2000)));
}

TEST_F(TrackControllerNodeTest, NaNOdometryNeverMovesTheRobot) {
  // Only NaN odometry from the start: the controller never has a valid pose.
  start(33, {}, test::planarPose(std::numeric_limits<double>::quiet_NaN(), 0.0));
  tester_->sendWaypoints(5, 0.5f);
  const auto seen = tester_->nextTwists(10);  // 1 s of commands
  ASSERT_EQ(seen.size(), 10u);
  for (const auto& t : seen) EXPECT_TRUE(Tester::isZero(t));
  // The same mission with valid odometry moves: the zero above came from the bad pose.
  tester_->setOdometry(test::planarPose(0.0, 0.0));
  EXPECT_TRUE(tester_->waitForMotion(milliseconds(2000)));
}

TEST_F(TrackControllerNodeTest, MismatchedSpeedsAreNotAMission) {
  start(34);
  tester_->sendWaypoints(3, 0.5f, 2);  // 3 poses, 2 speeds
  const auto seen = tester_->nextTwists(10);
  ASSERT_EQ(seen.size(), 10u);
  for (const auto& t : seen) EXPECT_TRUE(Tester::isZero(t));
  tester_->sendWaypoints(3, 0.5f);  // a matching pair
  EXPECT_TRUE(tester_->waitForMotion(milliseconds(2000)));
}

TEST_F(TrackControllerNodeTest, FollowsTheLatestTrajectoryAndStopsOnAStalePlan) {
  start(35, {"-p", "plan_timeout:=0.4"});
  tester_->streamPlan(true);
  ASSERT_TRUE(tester_->waitForMotion(milliseconds(5000))) << "a local plan should move the robot";
  tester_->streamPlan(false);
  tester_->twists.clear();
  ASSERT_TRUE(tester_->waitFor(
      [&] { return !tester_->twists.empty() && Tester::isZero(tester_->twists.back()); },
      milliseconds(3000)))
      << "a stale plan should stop the robot";
  for (const auto& t : tester_->nextTwists(3)) EXPECT_TRUE(Tester::isZero(t));
  // Waypoints arriving after the plan are followed, and no plan timeout applies to them.
  tester_->sendWaypoints(5, 0.5f);
  ASSERT_TRUE(tester_->waitForMotion(milliseconds(2000)));
  tester_->spinFor(milliseconds(700));  // beyond plan_timeout
  const auto later = tester_->nextTwists(3);
  ASSERT_EQ(later.size(), 3u);
  for (const auto& t : later) EXPECT_TRUE(Tester::moving(t));
}

TEST_F(TrackControllerNodeTest, StatusIsLatchedWithTheStateAndTheHold) {
  start(36);
  tester_->sendWaypoints(5, 0.5f);
  ASSERT_TRUE(tester_->waitForMotion(milliseconds(5000)));
  const auto stopped = tester_->call(kStop);
  ASSERT_TRUE(stopped.has_value() && stopped->success());
  // A subscriber that joins after the stop still gets the latest status (transient local).
  std::optional<nlohmann::json> status;
  auto sub = tester_->node().createSubscription<std_msgs::msg::String>(
      "/track_controller/status", ros::Qos::latched(),
      [&status](const std::shared_ptr<const std_msgs::msg::String>& m) {
        status = nlohmann::json::parse(m->data());
      });
  ASSERT_TRUE(tester_->waitFor([&] { return status && status->at("state") == "stopped"; },
                               milliseconds(5000)))
      << (status ? status->dump() : "no status");
  EXPECT_EQ(status->at("held"), true);
  EXPECT_EQ(status->at("waypoints"), 5);
  EXPECT_EQ(status->at("source"), "/waypoints");
  EXPECT_EQ(status->at("feasible"), true);
}

}  // namespace
}  // namespace orchard_nav
