// The built orchard_nav_bridge as a process: the shipped parameter file is accepted, bad
// parameters stop it with exit code 2 before it listens, a port in use with exit code 1, and
// SIGTERM ends it cleanly.
#include <gtest/gtest.h>

#include <sys/socket.h>

#include <fstream>

#include "../ros/child_process.hpp"
#include "bridge_test_support.hpp"

namespace orchard_nav {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

std::vector<std::string> env(int offset) {
  return {"ROS_DOMAIN_ID=" + std::to_string(test::testDomainId(offset))};
}

/// Runs the bridge with `args` after --ros-args and returns its exit status (-1: still running
/// after 10 s) and what it printed.
std::pair<int, std::string> runBridge(const std::vector<std::string>& args, int offset) {
  const std::string dir = test::scratchDir("bridge_process");
  std::vector<std::string> argv = {BRIDGE_PATH, "--ros-args"};
  argv.insert(argv.end(), args.begin(), args.end());
  test::ChildProcess bridge(argv, env(offset), dir + "/log");
  const int status = bridge.wait(seconds(10));
  return {status, test::readText(dir + "/log")};
}

TEST(BridgeProcess, ShippedParametersAreAcceptedAndSigtermEndsCleanly) {
  const int port = test::freeTcpPort();
  const std::string dir = test::scratchDir("bridge_process");
  test::ChildProcess bridge({BRIDGE_PATH, "--ros-args", "--params-file", PARAMS_FILE, "-p",
                             "port:=" + std::to_string(port)},
                            env(71), dir + "/log");
  bool listening = false;
  for (int i = 0; i < 150 && !listening && bridge.wait(milliseconds(0)) < 0; ++i) {
    listening = test::tcpListening(port);
    if (!listening) std::this_thread::sleep_for(milliseconds(100));
  }
  ASSERT_TRUE(listening) << test::readText(dir + "/log");
  EXPECT_EQ(bridge.stop(seconds(5)), 0) << test::readText(dir + "/log");
  EXPECT_NE(test::readText(dir + "/log")
                .find("Foxglove WebSocket server on ws://127.0.0.1:" + std::to_string(port)),
            std::string::npos);
}

TEST(BridgeProcess, BadParametersExitWithCode2NamingTheKey) {
  const std::string dir = test::scratchDir("bridge_params");
  std::ofstream(dir + "/unknown.yaml") << "bridge:\n  ros__parameters:\n    prot: 8765\n";
  const struct {
    std::vector<std::string> args;
    const char* expected;
  } cases[] = {
      {{"--params-file", dir + "/unknown.yaml"}, "prot"},
      {{"-p", "topics:=[/odom]"}, "topic_types has 11 entries but topics has 1"},
      {{"-p", "topic_qos:=[a,b,c,d,e,f,g,h,i,j,k]"},
       "parameter 'topic_qos' of node '/bridge': expected string array, each one of "
       "'best_effort' 'reliable' 'latched'"},
      {{"-p", "client_publish_types:=[nav_msgs/msg/Nope, std_msgs/msg/Float32MultiArray]"},
       "nav_msgs/msg/Nope"},
      {{"-p", "port:=70000"}, "port"},
      {{"-p", "address:=nowhere"}, "address: 'nowhere'"},
      {{"-p", "web_root:=" + dir}, "has no index.html"},
  };
  int offset = 72;
  for (const auto& c : cases) {
    const auto [status, log] = runBridge(c.args, offset++);
    EXPECT_EQ(status, 2) << c.args.back() << "\n" << log;
    EXPECT_NE(log.find(c.expected), std::string::npos) << c.args.back() << "\n" << log;
  }
}

TEST(BridgeProcess, PortInUseExitsWithCode1) {
  // Hold a listening socket on a port, then ask the bridge for it.
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t n = sizeof(a);
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)), 0);
  ASSERT_EQ(listen(fd, 1), 0);
  ASSERT_EQ(getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n), 0);
  const int port = ntohs(a.sin_port);
  const auto [status, log] =
      runBridge({"-p", "address:=127.0.0.1", "-p", "port:=" + std::to_string(port)}, 80);
  close(fd);
  EXPECT_EQ(status, 1) << log;
  EXPECT_NE(log.find("cannot listen on 127.0.0.1:" + std::to_string(port)), std::string::npos)
      << log;
}

}  // namespace
}  // namespace orchard_nav
