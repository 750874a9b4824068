// The built orchard_nav_bridge against the official Foxglove client (@foxglove/ws-protocol
// over ws, in node), over ws:// and over wss:// (a certificate the client trusts): this process
// plays the robot on DDS (an /odom publisher, a /track_controller/start Trigger server,
// /waypoints and /waypoint_speeds subscribers), the script subscribes, publishes and calls
// through the bridge and reports what it saw.
#include <gtest/gtest.h>

#include <fstream>

#include <cmath>

#include "../ros/child_process.hpp"
#include "bridge_test_support.hpp"
#include "orchard_nav/ros/node.hpp"

namespace orchard_nav {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;
using std::chrono::seconds;

constexpr int kMaxMessageBytes = 65536;

class Robot {
 public:
  explicit Robot(int domain)
      : context_(ros::ContextOptions{domain, false, 1u << 20}),
        node_(context_, ros::NodeOptions{"fake_robot", "/", {}}) {
    node_.finishParameters();
    odom_pub_ = node_.createPublisher<nav_msgs::msg::Odometry>("/odom", ros::Qos::defaults());
    waypoints_sub_ = node_.createSubscription<geometry_msgs::msg::PoseArray>(
        "/waypoints", ros::Qos::latched(),
        [this](const std::shared_ptr<const geometry_msgs::msg::PoseArray>& m) { waypoints = m; });
    speeds_sub_ = node_.createSubscription<std_msgs::msg::Float32MultiArray>(
        "/waypoint_speeds", ros::Qos::latched(),
        [this](const std::shared_ptr<const std_msgs::msg::Float32MultiArray>& m) { speeds = m; });
    start_ = node_.createService<ros::TriggerService>(
        "/track_controller/start",
        [this](const std_srvs::srv::Trigger_Request&, std_srvs::srv::Trigger_Response& r) {
          ++start_calls;
          r.success(true);
          r.message("started by the fake robot");
        });
    odom_.header().frame_id("odom");
    odom_.child_frame_id("base_link");
    odom_.pose().pose().position().x(1.25);
    odom_.pose().pose().position().y(-2.5);
    // yaw 90 degrees: q = (0, 0, sin 45°, cos 45°)
    odom_.pose().pose().orientation().z(std::sqrt(0.5));
    odom_.pose().pose().orientation().w(std::sqrt(0.5));
    odom_.twist().twist().linear().x(0.375);
    timer_ = node_.createTimer(milliseconds(50), [this] { odom_pub_->publish(odom_); });
  }

  /// Spins until `child` exits or `timeout`; returns its exit status (-1: still running).
  int spinUntilExit(test::ChildProcess& child, milliseconds timeout) {
    int status = -1;
    context_.executor().spinUntil(
        [&] {
          status = child.wait(milliseconds(0));
          return status >= 0;
        },
        timeout);
    return status;
  }
  bool spinUntil(const std::function<bool()>& done, milliseconds timeout) {
    return context_.executor().spinUntil(done, timeout);
  }

  int odomSubscribers() const { return odom_pub_->matchedSubscriptions(); }

  std::shared_ptr<const geometry_msgs::msg::PoseArray> waypoints;
  std::shared_ptr<const std_msgs::msg::Float32MultiArray> speeds;
  int start_calls = 0;

 private:
  ros::Context context_;
  ros::Node node_;
  nav_msgs::msg::Odometry odom_;
  std::shared_ptr<ros::Publisher<nav_msgs::msg::Odometry>> odom_pub_;
  std::shared_ptr<ros::Subscription<geometry_msgs::msg::PoseArray>> waypoints_sub_;
  std::shared_ptr<ros::Subscription<std_msgs::msg::Float32MultiArray>> speeds_sub_;
  std::shared_ptr<ros::ServiceServer<ros::TriggerService>> start_;
  std::unique_ptr<ros::Timer> timer_;
};

/// Whether the bridge runs with a certificate (wss://, https://) or without (ws://, http://).
class BridgeFoxgloveClient : public ::testing::TestWithParam<bool> {};

TEST_P(BridgeFoxgloveClient, SubscribesPublishesCallsAndSurvivesBadInput) {
  const bool tls = GetParam();
  const int domain = test::testDomainId(61);
  const int port = test::freeTcpPort();
  const std::string dir = test::scratchDir("bridge_client");
  const std::vector<std::string> env = {"ROS_DOMAIN_ID=" + std::to_string(domain)};
  // With a token, given as the Foxglove app gives it: in the URL's query (the upgrade without
  // it is refused: test_bridge_auth_process.cpp).
  const std::string token = "foxglove-client-test-token-42";
  std::ofstream(dir + "/token") << token << "\n";
  std::vector<std::string> argv = {
      BRIDGE_PATH, "--ros-args",
      "-p",        "port:=" + std::to_string(port),
      "-p",        "max_message_bytes:=" + std::to_string(kMaxMessageBytes),
      "-p",        "auth_token_file:=" + dir + "/token"};
  std::vector<std::string> client_env;
  if (tls) {
    test::makeServerCertificate(dir);
    argv.insert(argv.end(), {"-p", "tls_certificate_file:=" + dir + "/cert.pem", "-p",
                             "tls_private_key_file:=" + dir + "/key.pem"});
    client_env.push_back("NODE_EXTRA_CA_CERTS=" + dir + "/cert.pem");
  }
  test::ChildProcess bridge(argv, env, dir + "/bridge.log");
  Robot robot(domain);
  ASSERT_TRUE(robot.spinUntil([&] { return test::tcpListening(port); }, seconds(15)))
      << test::readText(dir + "/bridge.log");

  const std::string result_path = dir + "/result.json";
  const std::string scheme = tls ? "wss://" : "ws://";
  test::ChildProcess client({NODE_PATH, BRIDGE_JS_DIR "/foxglove_client.mjs",
                             scheme + "127.0.0.1:" + std::to_string(port) + "/?token=" + token,
                             result_path, std::to_string(kMaxMessageBytes)},
                            client_env, dir + "/client.log");
  const int status = robot.spinUntilExit(client, seconds(50));
  const json r = test::readJson(result_path);
  ASSERT_EQ(status, 0) << r.dump(1) << "\n" << test::readText(dir + "/client.log");

  // Handshake and advertisements.
  EXPECT_EQ(r["protocol"], "foxglove.websocket.v1");
  EXPECT_EQ(r["serverInfo"]["capabilities"], json({"clientPublish", "services"}));
  bool odom_advertised = false;
  for (const json& c : r["channels"]) {
    EXPECT_EQ(c["encoding"], "cdr");
    EXPECT_EQ(c["schemaEncoding"], "ros2msg");
    if (c["topic"] == "/odom") odom_advertised = c["schemaName"] == "nav_msgs/msg/Odometry";
  }
  EXPECT_TRUE(odom_advertised);
  EXPECT_EQ(r["channels"].size(), 11u) << "every topic of params/bridge.yaml's defaults";
  EXPECT_TRUE(r["unparsableSchemas"].empty()) << r["unparsableSchemas"].dump(1);

  // The Odometry this process published, decoded by the Foxglove CDR reader from the
  // advertised schema: XCDR1 little-endian header 00 01 00 00 and the values set above.
  const json& odom = r["odom"];
  EXPECT_EQ(odom["encapsulation"], json({0, 1, 0, 0}));
  EXPECT_EQ(odom["frame_id"], "odom");
  EXPECT_EQ(odom["child_frame_id"], "base_link");
  EXPECT_DOUBLE_EQ(odom["x"].get<double>(), 1.25);
  EXPECT_DOUBLE_EQ(odom["y"].get<double>(), -2.5);
  EXPECT_NEAR(odom["qz"].get<double>(), std::sqrt(0.5), 1e-12);
  EXPECT_DOUBLE_EQ(odom["vx"].get<double>(), 0.375);

  // The mission the script published arrived on DDS, decoded by our generated types.
  ASSERT_TRUE(robot.spinUntil([&] { return robot.waypoints && robot.speeds; }, seconds(5)));
  ASSERT_EQ(robot.waypoints->poses().size(), 3u);
  EXPECT_EQ(robot.waypoints->header().frame_id(), "odom");
  EXPECT_DOUBLE_EQ(robot.waypoints->poses()[1].position().x(), 3.0);
  EXPECT_DOUBLE_EQ(robot.waypoints->poses()[2].position().y(), -0.5);
  EXPECT_EQ(robot.speeds->data(), (std::vector<float>{0.5f, 0.0f, 0.25f}));
  EXPECT_EQ(r["speedsEcho"], json({0.5, 0.0, 0.25}));
  EXPECT_EQ(r["secondClientSpeeds"], json({0.5, 0.0, 0.25}));

  // The Trigger call reached our server once and its CDR reply came back.
  EXPECT_EQ(robot.start_calls, 1);
  EXPECT_EQ(r["startReply"]["callId"], 41);
  EXPECT_EQ(r["startReply"]["encoding"], "cdr");
  EXPECT_EQ(r["startReply"]["success"], true);
  EXPECT_EQ(r["startReply"]["message"], "started by the fake robot");

  // A service nobody serves fails at once with the reason.
  EXPECT_EQ(r["stopFailure"]["serviceId"], 2);
  EXPECT_NE(r["stopFailure"]["message"].get<std::string>().find("no server"), std::string::npos);

  // Nine bad messages, nine error statuses, and the connection kept working.
  ASSERT_EQ(r["badInputStatuses"].size(), 9u) << r["badInputStatuses"].dump(1);
  for (const json& s : r["badInputStatuses"]) EXPECT_EQ(s["level"], 2) << s.dump();
  const std::string all = r["badInputStatuses"].dump();
  for (const char* expected :
       {"malformed JSON", "unsupported op 'frobnicate'", "unknown channel id 9999",
        "unknown binary opcode 9", "not advertised", "truncated", "exceeds max_message_bytes"}) {
    EXPECT_NE(all.find(expected), std::string::npos) << expected;
  }
  EXPECT_EQ(r["servedAfterBadInput"], true);
  EXPECT_EQ(r["hardLimitCloseCode"], 1009);
  EXPECT_EQ(r["plainClient"], "http 400");

  EXPECT_EQ(r["sdkProtocol"], "foxglove.sdk.v1");
  EXPECT_EQ(r["sdkServerInfo"], "serverInfo");
  EXPECT_EQ(r["pageOrigin"],
            (tls ? "https://127.0.0.1:" : "http://127.0.0.1:") + std::to_string(port));
  EXPECT_EQ(r["httpIndex"]["status"], 200);
  EXPECT_EQ(r["httpIndex"]["type"], "text/html; charset=utf-8");
  EXPECT_EQ(r["httpIndex"]["hasTitle"], true);
  EXPECT_EQ(r["httpMissing"], 404);
  EXPECT_EQ(r["httpTraversal"], 404);

  // Lazy relays: the client received /odom, so the bridge had a reader; with no client left
  // it deletes it and our writer loses its only subscriber.
  EXPECT_TRUE(robot.spinUntil([&] { return robot.odomSubscribers() == 0; }, seconds(10)))
      << "the bridge kept its /odom reader after the last client left";

  // The bridge is still running and exits cleanly on SIGTERM.
  EXPECT_EQ(bridge.wait(milliseconds(0)), -1);
  EXPECT_EQ(bridge.stop(seconds(5)), 0) << test::readText(dir + "/bridge.log");
}

INSTANTIATE_TEST_SUITE_P(Transports, BridgeFoxgloveClient, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? "Wss" : "Ws";
                         });

}  // namespace
}  // namespace orchard_nav
