// The mission page end to end: orchard_nav_sim (open field), orchard_nav_track_controller
// (autostart off, so only Start moves the robot) and orchard_nav_bridge (with a token) as
// processes, the bridge over https:// and wss:// (a certificate made for the test), and the page
// in headless chromium (playwright-core) logging in (a wrong token first), then clicking four
// waypoints, dragging the third, removing the fourth, setting the second speed to 0, publishing and
// pressing Start. This process checks on DDS that the mission arrived as clicked and that the
// simulated robot drives, pauses at the zero-speed waypoint and goes on.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "../ros/child_process.hpp"
#include "bridge_test_support.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;
using std::chrono::seconds;

struct Point {
  double x, y;
};
// The mission mission_page.mjs edits on the map [m, odom]: clicked, the third dragged there.
const Point kClicked[3] = {{1.5, 0.0}, {3.0, 0.5}, {4.5, 0.5}};
// One screen pixel at the page's default 60 px/m is 1.7 cm; a click lands within a pixel.
constexpr double kClickTolerance = 0.04;

struct Sample {
  double t, x, y, v;
};

class Observer {
 public:
  explicit Observer(int domain)
      : context_(ros::ContextOptions{domain, false, 1u << 20}),
        node_(context_, ros::NodeOptions{"mission_page_observer", "/", {}}) {
    node_.finishParameters();
    waypoints_sub_ = node_.createSubscription<geometry_msgs::msg::PoseArray>(
        "/waypoints", ros::Qos::latched(),
        [this](const std::shared_ptr<const geometry_msgs::msg::PoseArray>& m) { waypoints = m; });
    speeds_sub_ = node_.createSubscription<std_msgs::msg::Float32MultiArray>(
        "/waypoint_speeds", ros::Qos::latched(),
        [this](const std::shared_ptr<const std_msgs::msg::Float32MultiArray>& m) { speeds = m; });
    truth_sub_ = node_.createSubscription<nav_msgs::msg::Odometry>(
        "/sim/ground_truth", ros::Qos::bestEffortLatest(),
        [this](const std::shared_ptr<const nav_msgs::msg::Odometry>& m) {
          const double t =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
          track.push_back({t, m->pose().pose().position().x(), m->pose().pose().position().y(),
                           m->twist().twist().linear().x()});
        });
    // Conditions on child processes and sockets do not wake the executor: re-check every 20 ms.
    tick_ = node_.createTimer(milliseconds(20), [] {});
  }
  bool spinUntil(const std::function<bool()>& done, milliseconds timeout) {
    return context_.executor().spinUntil(done, timeout);
  }

  std::shared_ptr<const geometry_msgs::msg::PoseArray> waypoints;
  std::shared_ptr<const std_msgs::msg::Float32MultiArray> speeds;
  std::vector<Sample> track;

 private:
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  ros::Context context_;
  ros::Node node_;
  std::shared_ptr<ros::Subscription<geometry_msgs::msg::PoseArray>> waypoints_sub_;
  std::shared_ptr<ros::Subscription<std_msgs::msg::Float32MultiArray>> speeds_sub_;
  std::shared_ptr<ros::Subscription<nav_msgs::msg::Odometry>> truth_sub_;
  std::unique_ptr<ros::Timer> tick_;
};

double distance(const Sample& s, const Point& p) { return std::hypot(s.x - p.x, s.y - p.y); }

/// The longest stretch [s] during which the robot stayed within `radius` of `p` at a speed
/// below `v_rest`.
double longestRestNear(const std::vector<Sample>& track, const Point& p, double radius,
                       double v_rest) {
  double best = 0.0;
  std::optional<double> since;
  for (const Sample& s : track) {
    if (distance(s, p) < radius && std::abs(s.v) < v_rest) {
      if (!since) since = s.t;
      best = std::max(best, s.t - *since);
    } else {
      since.reset();
    }
  }
  return best;
}

TEST(BridgeMissionPage, ClickedMissionDrivesTheSimulatedRobotAndPausesAtTheZeroSpeedWaypoint) {
  const int domain = test::testDomainId(62);
  const int port = test::freeTcpPort();
  const std::string dir = test::scratchDir("mission_page");
  const std::vector<std::string> env = {"ROS_DOMAIN_ID=" + std::to_string(domain)};
  test::ChildProcess sim(
      {SIM_PATH, "--ros-args", "-p", "world_file:=" PARAMS_DIR "/worlds/open_field.yaml", "-p",
       "lidar_enabled:=false"},
      env, dir + "/sim.log");
  test::ChildProcess controller({TRACK_CONTROLLER_PATH, "--ros-args", "--params-file",
                                 PARAMS_DIR "/track_controller.yaml", "-p", "autostart:=false"},
                                env, dir + "/track_controller.log");
  // With a token: the page must log in first (docs/bridge.md); with TLS, as on a shared network.
  const std::string token = "mission-page-test-token-0123456789";
  std::ofstream(dir + "/token") << token << "\n";
  test::makeServerCertificate(dir);
  test::ChildProcess bridge(
      {BRIDGE_PATH, "--ros-args", "--params-file", PARAMS_DIR "/bridge.yaml", "-p",
       "port:=" + std::to_string(port), "-p", "auth_token_file:=" + dir + "/token", "-p",
       "tls_certificate_file:=" + dir + "/cert.pem", "-p",
       "tls_private_key_file:=" + dir + "/key.pem"},
      env, dir + "/bridge.log");
  Observer observer(domain);
  const auto logs = [&] {
    return "\n--- bridge\n" + test::readText(dir + "/bridge.log") + "\n--- track_controller\n" +
           test::readText(dir + "/track_controller.log") + "\n--- sim\n" +
           test::readText(dir + "/sim.log");
  };
  ASSERT_TRUE(observer.spinUntil([&] { return test::tcpListening(port); }, seconds(15))) << logs();
  ASSERT_TRUE(observer.spinUntil([&] { return !observer.track.empty(); }, seconds(15)))
      << "no /sim/ground_truth" << logs();

  const std::string result_path = dir + "/page.json";
  test::ChildProcess page({NODE_PATH, BRIDGE_JS_DIR "/mission_page.mjs",
                           "https://127.0.0.1:" + std::to_string(port) + "/", result_path,
                           CHROMIUM_PATH, dir + "/mission_page.png", token},
                          {}, dir + "/page.log");
  int status = -1;
  observer.spinUntil(
      [&] {
        status = page.wait(milliseconds(0));
        return status >= 0;
      },
      seconds(45));
  const json r = test::readJson(result_path);
  ASSERT_EQ(status, 0) << r.dump(1) << "\n" << test::readText(dir + "/page.log") << logs();

  // What the page showed.
  EXPECT_EQ(r["loginPage"], "/login.html") << "without the cookie the page should ask to log in";
  EXPECT_EQ(r["wrongTokenRefused"], true);
  EXPECT_EQ(r["afterLogin"], "/");
  EXPECT_EQ(r["pageProtocol"], "https:");
  EXPECT_EQ(r["bridgeUrl"], "wss://127.0.0.1:" + std::to_string(port));
  EXPECT_EQ(r["loginCookie"], json({{"httpOnly", true}, {"secure", true}, {"sameSite", "Strict"}}));
  EXPECT_NE(test::readText(dir + "/bridge.log").find("mission page login refused"),
            std::string::npos);
  EXPECT_EQ(r["rowClasses"], json({"", "stop", ""}));
  ASSERT_EQ(r["afterEdit"].size(), 3u) << "the fourth waypoint should be removed";
  EXPECT_NEAR(r["afterEdit"][2][0].get<double>(), kClicked[2].x, kClickTolerance) << "dragged";
  EXPECT_NEAR(r["afterEdit"][2][1].get<double>(), kClicked[2].y, kClickTolerance) << "dragged";
  EXPECT_EQ(r["dirtyHidden"], true) << "the page should see its mission published";
  EXPECT_EQ(r["lastReply"]["success"], true) << r["lastReply"].dump();
  EXPECT_NE(r["motionText"].get<std::string>().find("moving"), std::string::npos);
  EXPECT_TRUE(r["consoleErrors"].empty()) << r["consoleErrors"].dump(1);

  // The mission on DDS: three poses where the operator clicked, speeds 0.5, 0, 0.5 (the page's
  // default speed for new waypoints is 0.5 m/s), first pose facing the second.
  ASSERT_TRUE(observer.waypoints && observer.speeds);
  ASSERT_EQ(observer.waypoints->poses().size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(observer.waypoints->poses()[i].position().x(), kClicked[i].x, kClickTolerance) << i;
    EXPECT_NEAR(observer.waypoints->poses()[i].position().y(), kClicked[i].y, kClickTolerance) << i;
  }
  const auto& q = observer.waypoints->poses()[0].orientation();
  const double yaw0 = std::atan2(2.0 * q.w() * q.z(), 1.0 - 2.0 * q.z() * q.z());
  EXPECT_NEAR(yaw0, std::atan2(0.5, 1.5), 0.05);  // towards (3.0, 0.5) from (1.5, 0.0)
  EXPECT_EQ(observer.speeds->data(), (std::vector<float>{0.5f, 0.0f, 0.5f}));

  // The robot drives, rests at waypoint 2 (pause_duration 2 s in params/track_controller.yaml;
  // at least 1 s at < 0.02 m/s within 0.3 m counts, reach_radius is 0.15 m) and then goes on to
  // waypoint 3.
  const Point wp2 = kClicked[1];
  const Point wp3 = kClicked[2];
  const bool paused_and_resumed = observer.spinUntil(
      [&] {
        if (longestRestNear(observer.track, wp2, 0.3, 0.02) < 1.0) return false;
        return distance(observer.track.back(), wp3) < 0.5;
      },
      seconds(40));
  const Sample& last = observer.track.back();
  EXPECT_TRUE(paused_and_resumed) << "rest near waypoint 2: "
                                  << longestRestNear(observer.track, wp2, 0.3, 0.02)
                                  << " s; robot at (" << last.x << ", " << last.y << ")" << logs();
  EXPECT_EQ(bridge.stop(seconds(5)), 0) << test::readText(dir + "/bridge.log");
}

}  // namespace
}  // namespace orchard_nav
