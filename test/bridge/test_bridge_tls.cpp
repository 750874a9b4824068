// The built orchard_nav_bridge with a certificate and a token (wss://, https://) against the
// official Foxglove client in node (js/tls_client.mjs), which trusts only the test's
// certificate: without the token or with a wrong one the upgrade is refused (401) and logged,
// with it the client gets serverInfo and the channels; plain ws:// to the TLS port and a client
// that does not trust the certificate get nothing; the page over https needs the token and its
// login cookie is Secure.
#include <gtest/gtest.h>

#include <fstream>

#include "../ros/child_process.hpp"
#include "bridge_test_support.hpp"

namespace orchard_nav {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;
using std::chrono::seconds;

TEST(BridgeTls, OnlyClientsWithTheTokenAndTrustingTheCertificateAreServed) {
  const int port = test::freeTcpPort();
  const std::string dir = test::scratchDir("bridge_tls");
  const std::string token = "tls-client-test-token-0123456789";
  std::ofstream(dir + "/token") << token << "\n";
  test::makeServerCertificate(dir);
  const std::string other = test::scratchDir("bridge_tls_other_ca");
  test::makeServerCertificate(other);
  test::ChildProcess bridge(
      {BRIDGE_PATH, "--ros-args", "--params-file", PARAMS_FILE, "-p",
       "port:=" + std::to_string(port), "-p", "auth_token_file:=" + dir + "/token", "-p",
       "tls_certificate_file:=" + dir + "/cert.pem", "-p",
       "tls_private_key_file:=" + dir + "/key.pem"},
      {"ROS_DOMAIN_ID=" + std::to_string(test::testDomainId(63))}, dir + "/bridge.log");
  const auto log = [&] { return test::readText(dir + "/bridge.log"); };
  for (int i = 0; i < 150 && !test::tcpListening(port); ++i) {
    std::this_thread::sleep_for(milliseconds(100));
  }
  ASSERT_TRUE(test::tcpListening(port)) << log();
  EXPECT_NE(log().find("wss://0.0.0.0:" + std::to_string(port)), std::string::npos) << log();

  const std::string result_path = dir + "/result.json";
  test::ChildProcess client(
      {NODE_PATH, BRIDGE_JS_DIR "/tls_client.mjs", "127.0.0.1:" + std::to_string(port), token,
       result_path, other + "/cert.pem"},
      {"NODE_EXTRA_CA_CERTS=" + dir + "/cert.pem"}, dir + "/client.log");
  const int status = client.wait(seconds(60));
  const json r = test::readJson(result_path);
  ASSERT_EQ(status, 0) << r.dump(1) << "\n" << test::readText(dir + "/client.log") << log();

  EXPECT_EQ(r["noToken"], "http 401");
  EXPECT_EQ(r["wrongToken"], "http 401");
  EXPECT_EQ(r["rightToken"], "open serverInfo");
  EXPECT_EQ(r["bearer"], "open serverInfo");
  // A plain HTTP upgrade on the TLS port is no TLS ClientHello: the bridge drops it unanswered.
  EXPECT_EQ(r["plainWs"].get<std::string>().rfind("error", 0), 0u) << r["plainWs"];
  EXPECT_EQ(r["untrusted"], "error DEPTH_ZERO_SELF_SIGNED_CERT");
  EXPECT_EQ(r["protocol"], "foxglove.websocket.v1");
  EXPECT_EQ(r["serverName"], "orchard_nav_bridge");
  for (const char* topic : {"/odom", "/waypoints", "/cmd_vel"}) {
    EXPECT_NE(r["channelTopics"].dump().find(std::string("\"") + topic + "\""), std::string::npos)
        << topic << " of params/bridge.yaml not advertised: " << r["channelTopics"].dump();
  }

  EXPECT_EQ(r["pageWithoutToken"]["status"], 303);
  EXPECT_EQ(r["pageWithoutToken"]["location"], "/login.html");
  EXPECT_EQ(r["pageWithToken"]["status"], 200);
  EXPECT_EQ(r["pageWithToken"]["hasTitle"], true);
  EXPECT_EQ(r["loginCookie"],
            "orchard_nav_token=" + token + "; Path=/; HttpOnly; SameSite=Strict; Secure");

  EXPECT_NE(log().find("wrong token (1 failed attempts)"), std::string::npos) << log();
  EXPECT_EQ(bridge.wait(milliseconds(0)), -1) << "the bridge should still run" << log();
  EXPECT_EQ(bridge.stop(seconds(5)), 0) << log();
}

}  // namespace
}  // namespace orchard_nav
