// The built orchard_nav_bridge with a token (auth_token_file): HTTP requests and WebSocket
// upgrades over a real socket, with no, a wrong and the right token; the mission page's
// login; the lockout after repeated wrong tokens; the client limit; the default address
// (loopback without a token); and unusable TLS files refused at start.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>

#include "../ros/child_process.hpp"
#include "bridge_test_support.hpp"

namespace orchard_nav {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
const std::string kToken = "s3cret-token-for-the-bridge-test";

// Sends one HTTP/1.1 request to 127.0.0.1:port and returns the response head (status line and
// headers), or "" if the connection failed.
std::string request(int port, const std::string& text) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0) {
    close(fd);
    return "";
  }
  timeval timeout{5, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
  (void)!write(fd, text.data(), text.size());
  std::string response;
  char buf[4096];
  while (response.find("\r\n\r\n") == std::string::npos) {
    const ssize_t n = read(fd, buf, sizeof(buf));
    if (n <= 0) break;
    response.append(buf, static_cast<std::size_t>(n));
  }
  close(fd);
  return response.substr(0, response.find("\r\n\r\n"));
}

std::string get(int port, const std::string& path, const std::string& extra_headers = "") {
  return request(port, "GET " + path + " HTTP/1.1\r\nHost: localhost\r\n" + extra_headers +
                           "Connection: close\r\n\r\n");
}

std::string upgrade(int port, const std::string& path, const std::string& extra_headers = "") {
  return request(port, "GET " + path +
                           " HTTP/1.1\r\nHost: localhost\r\nUpgrade: websocket\r\n"
                           "Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                           "Sec-WebSocket-Version: 13\r\n"
                           "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n" +
                           extra_headers + "\r\n");
}

std::string status(const std::string& head) { return head.substr(0, head.find("\r\n")); }

class SecuredBridge : public ::testing::Test {
 protected:
  /// Starts the bridge, with auth_token_file naming a file that holds kToken if `with_token`.
  void start(bool with_token, const std::vector<std::string>& extra = {}) {
    dir_ = test::scratchDir("bridge_auth");
    std::ofstream(dir_ + "/token") << kToken << "\n";
    port_ = test::freeTcpPort();
    std::vector<std::string> argv = {BRIDGE_PATH, "--ros-args", "--params-file",
                                     PARAMS_FILE, "-p",         "port:=" + std::to_string(port_)};
    if (with_token) argv.insert(argv.end(), {"-p", "auth_token_file:=" + dir_ + "/token"});
    argv.insert(argv.end(), extra.begin(), extra.end());
    bridge_ = std::make_unique<test::ChildProcess>(
        argv, std::vector<std::string>{"ROS_DOMAIN_ID=" + std::to_string(test::testDomainId(90))},
        dir_ + "/log");
    for (int i = 0; i < 150 && !test::tcpListening(port_); ++i) {
      std::this_thread::sleep_for(milliseconds(100));
    }
    ASSERT_TRUE(test::tcpListening(port_)) << log();
  }
  std::string log() const { return test::readText(dir_ + "/log"); }
  std::string dir_;
  int port_ = 0;
  std::unique_ptr<test::ChildProcess> bridge_;
};

TEST_F(SecuredBridge, UpgradeAndPagesNeedTheTokenComparedExactly) {
  start(true);
  EXPECT_NE(log().find("ws://0.0.0.0:"), std::string::npos) << "with a token: all interfaces";
  EXPECT_EQ(status(upgrade(port_, "/")), "HTTP/1.1 401 Unauthorized");
  EXPECT_EQ(status(upgrade(port_, "/?token=" + kToken + "x")), "HTTP/1.1 401 Unauthorized");
  EXPECT_EQ(status(upgrade(port_, "/?token=" + kToken)), "HTTP/1.1 101 Switching Protocols");
  EXPECT_EQ(status(upgrade(port_, "/", "Authorization: Bearer " + kToken + "\r\n")),
            "HTTP/1.1 101 Switching Protocols");
  EXPECT_EQ(status(upgrade(port_, "/", "Cookie: orchard_nav_token=" + kToken + "\r\n")),
            "HTTP/1.1 101 Switching Protocols");
  // The page: redirected to the public login page without the token, served with it.
  const std::string page = get(port_, "/");
  EXPECT_EQ(status(page), "HTTP/1.1 303 See Other");
  EXPECT_NE(page.find("Location: /login.html"), std::string::npos) << page;
  EXPECT_EQ(status(get(port_, "/login.html")), "HTTP/1.1 200 OK");
  EXPECT_EQ(status(get(port_, "/mission.js")), "HTTP/1.1 401 Unauthorized");
  EXPECT_EQ(status(get(port_, "/mission.js", "Cookie: orchard_nav_token=" + kToken + "\r\n")),
            "HTTP/1.1 200 OK");
  EXPECT_NE(log().find("wrong token"), std::string::npos) << log();
}

TEST_F(SecuredBridge, LoginSetsAnHttpOnlyCookieAndWrongTokensAreLockedOut) {
  start(true);
  const auto post = [&](const std::string& body) {
    return request(port_,
                   "POST /login HTTP/1.1\r\nHost: localhost\r\n"
                   "Content-Type: application/x-www-form-urlencoded\r\nContent-Length: " +
                       std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body);
  };
  const std::string ok = post("token=" + kToken);
  EXPECT_EQ(status(ok), "HTTP/1.1 303 See Other") << ok;
  EXPECT_NE(ok.find("Set-Cookie: orchard_nav_token=" + kToken +
                    "; Path=/; HttpOnly; "
                    "SameSite=Strict"),
            std::string::npos)
      << ok;
  EXPECT_NE(ok.find("Location: /\r\n"), std::string::npos) << ok;
  const std::string bad = post("token=nope");
  EXPECT_NE(bad.find("Location: /login.html?failed=1"), std::string::npos) << bad;
  // Five wrong tokens from this address: locked out, even with the right one.
  for (int i = 0; i < 4; ++i) upgrade(port_, "/?token=guess" + std::to_string(i));
  EXPECT_EQ(status(upgrade(port_, "/?token=" + kToken)), "HTTP/1.1 429 Too Many Requests");
  EXPECT_NE(log().find("locked out"), std::string::npos) << log();
}

TEST_F(SecuredBridge, ClientsBeyondMaxClientsAreRefused) {
  start(false, {"-p", "max_clients:=1"});
  EXPECT_NE(log().find("ws://127.0.0.1:"), std::string::npos) << "without a token: loopback";
  // Keep one WebSocket open, then ask for a second.
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port_));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)), 0);
  const std::string first =
      "GET / HTTP/1.1\r\nHost: localhost\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
      "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n";
  ASSERT_EQ(write(fd, first.data(), first.size()), static_cast<ssize_t>(first.size()));
  char buf[256];
  ASSERT_GT(read(fd, buf, sizeof(buf)), 0);
  EXPECT_EQ(status(upgrade(port_, "/")), "HTTP/1.1 503 Service Unavailable");
  close(fd);
}

// Unusable TLS files stop the bridge at start with a message naming the parameter, instead of
// serving plain ws:// or failing every handshake later.
TEST(BridgeTlsParameters, BadCertificateOrKeyStopsTheBridgeWithAClearMessage) {
  const std::string dir = test::scratchDir("bridge_tls_parameters");
  test::makeServerCertificate(dir);
  const std::string other = test::scratchDir("bridge_tls_parameters_other");
  test::makeServerCertificate(other);
  std::ofstream(dir + "/garbage.pem") << "not a certificate\n";
  const auto run = [&](const std::vector<std::string>& parameters, const std::string& name) {
    std::vector<std::string> argv = {BRIDGE_PATH, "--ros-args", "--params-file",
                                     PARAMS_FILE, "-p",         "port:=0"};
    for (const std::string& p : parameters) argv.insert(argv.end(), {"-p", p});
    test::ChildProcess bridge(argv, {"ROS_DOMAIN_ID=" + std::to_string(test::testDomainId(91))},
                              dir + "/" + name);
    const int status = bridge.wait(seconds(30));
    return std::make_pair(status, test::readText(dir + "/" + name));
  };
  const std::string cert = "tls_certificate_file:=" + dir + "/cert.pem";
  const std::string key = "tls_private_key_file:=" + dir + "/key.pem";
  const auto [alone, alone_log] = run({cert}, "alone.log");
  EXPECT_GT(alone, 0) << alone_log;
  EXPECT_NE(alone_log.find("go together"), std::string::npos) << alone_log;
  const auto [garbage, garbage_log] =
      run({"tls_certificate_file:=" + dir + "/garbage.pem", key}, "garbage.log");
  EXPECT_GT(garbage, 0) << garbage_log;
  EXPECT_NE(garbage_log.find("tls_certificate_file: cannot load"), std::string::npos)
      << garbage_log;
  const auto [missing, missing_log] =
      run({cert, "tls_private_key_file:=" + dir + "/none.pem"}, "missing.log");
  EXPECT_GT(missing, 0) << missing_log;
  EXPECT_NE(missing_log.find("tls_private_key_file: cannot load"), std::string::npos)
      << missing_log;
  const auto [mismatch, mismatch_log] =
      run({cert, "tls_private_key_file:=" + other + "/key.pem"}, "mismatch.log");
  EXPECT_GT(mismatch, 0) << mismatch_log;
  EXPECT_NE(mismatch_log.find("tls_private_key_file: cannot load"), std::string::npos)
      << mismatch_log;
  EXPECT_NE(mismatch_log.find("key values mismatch"), std::string::npos) << mismatch_log;
}

}  // namespace
}  // namespace orchard_nav
