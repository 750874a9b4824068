// Discovery settings on the wire (discovery.hpp): probes of our layer (discovery_probe.cpp),
// each configured only by its environment as a Jazzy node is, in network namespaces this test
// makes, so what is checked depends neither on the machine's interfaces nor on other tests.
// A "nobody discovered" claim is checked against a control that did discover in the same
// network, plus one more SPDP announcement period of Fast DDS (3 s), the time a participant
// that could be reached would need to be found.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "network_namespace.hpp"
#include "process_log.hpp"
#include "test_environment.hpp"

namespace orchard_nav {
namespace {

using namespace std::chrono_literals;
using test::ChildProcess;
using test::NetworkNamespace;
using test::ProcessLog;

constexpr auto kFound = 30s;              // generous: a loaded 2-core machine
constexpr auto kAnnouncementWindow = 4s;  // one Fast DDS announcement period (3 s) and a margin

struct Discovery {
  std::string range;  // ROS_AUTOMATIC_DISCOVERY_RANGE
  std::string static_peers = "";
  std::string server = "";  // ROS_DISCOVERY_SERVER
  std::string localhost_only = "";
  std::string super_client = "";  // ROS_SUPER_CLIENT
};

// Every discovery variable set deliberately, so nothing depends on the shell's.
std::vector<std::string> environmentOf(const Discovery& d) {
  return {"ROS_DOMAIN_ID=" + std::to_string(test::processDomainId()),
          "ROS_AUTOMATIC_DISCOVERY_RANGE=" + d.range,
          "ROS_STATIC_PEERS=" + d.static_peers,
          "ROS_DISCOVERY_SERVER=" + d.server,
          "ROS_LOCALHOST_ONLY=" + d.localhost_only,
          "ROS_SUPER_CLIENT=" + d.super_client};
}

// One probe: a child in a namespace, with its log.
struct Probe {
  /// `arguments`: "--bare" for a plain Fast DDS participant (discovery_probe.cpp).
  Probe(const NetworkNamespace& ns, const std::string& tag, const Discovery& d,
        const std::string& arguments = "")
      : log(tag),
        process(
            ns.shell("'" DISCOVERY_PROBE_PATH "' " + arguments + " > '" + log.path() + "' 2>&1"),
            environmentOf(d)) {}
  ~Probe() { process.stop(); }
  /// The last count the probe printed (0 before any).
  int discovered() const {
    const std::string line = log.last("DISCOVERED ");
    return line.empty() ? 0 : std::stoi(line.substr(11));
  }
  ProcessLog log;
  ChildProcess process;
};

std::string logsOf(const std::vector<const Probe*>& probes) {
  std::string all;
  for (const Probe* p : probes) all += "--- " + p->log.path() + "\n" + p->log.text();
  return all;
}

class DiscoveryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!NetworkNamespace::available()) GTEST_SKIP() << "needs root and iproute2 (ip netns)";
  }
};

TEST_F(DiscoveryTest, LocalhostRangeDoesNotReachAnotherNamespaceWhileSubnetDoes) {
  NetworkNamespace here("lh"), there("lt");
  NetworkNamespace::link(here, there, 214);
  Probe subnet(here, "subnet", {"SUBNET"});
  Probe localhost(here, "localhost", {"LOCALHOST"});
  Probe remote(there, "remote", {"SUBNET"});
  const auto logs = [&] { return logsOf({&subnet, &localhost, &remote}); };
  // SUBNET: multicast over the veth; the LOCALHOST probe finds the SUBNET one on 127.0.0.1.
  ASSERT_TRUE(ProcessLog::waitFor(
      [&] { return subnet.discovered() == 2 && remote.discovered() >= 1; }, kFound))
      << logs();
  ASSERT_TRUE(ProcessLog::waitFor([&] { return localhost.discovered() >= 1; }, kFound)) << logs();
  ProcessLog::waitFor([] { return false; }, kAnnouncementWindow);
  EXPECT_EQ(localhost.discovered(), 1) << "LOCALHOST must not reach the other namespace\n"
                                       << logs();
  EXPECT_EQ(remote.discovered(), 1) << "only the SUBNET probe reaches the other namespace\n"
                                    << logs();
}

TEST_F(DiscoveryTest, OffRangeDiscoversNobodyAndIgnoresStaticPeersAsRclDoes) {
  NetworkNamespace ns("off");
  Probe off(ns, "off", {"OFF", "127.0.0.1"});
  Probe first(ns, "first", {"LOCALHOST"});
  Probe second(ns, "second", {"LOCALHOST"});
  const auto logs = [&] { return logsOf({&off, &first, &second}); };
  ASSERT_TRUE(ProcessLog::waitFor(
      [&] { return first.discovered() >= 1 && second.discovered() >= 1; }, kFound))
      << logs();
  ASSERT_TRUE(ProcessLog::waitFor([&] { return off.log.hasLine("READY"); }, kFound)) << logs();
  ProcessLog::waitFor([] { return false; }, kAnnouncementWindow);
  EXPECT_EQ(off.discovered(), 0) << logs();
  EXPECT_EQ(first.discovered(), 1) << "the OFF participant must not be discovered\n" << logs();
  EXPECT_EQ(second.discovered(), 1) << logs();
}

TEST_F(DiscoveryTest, LocalhostOnlyIsLocalhostRangeAndDropsStaticPeers) {
  NetworkNamespace here("loh"), there("lot");
  NetworkNamespace::link(here, there, 215);
  // ROS_LOCALHOST_ONLY=1 wins over SUBNET and over a static peer that would reach `there`.
  Probe legacy(here, "legacy", {"SUBNET", "10.215.0.2", "", "1"});
  Probe remote(there, "remote", {"SUBNET"});
  Probe control(there, "control", {"LOCALHOST", "10.215.0.1"});
  const auto logs = [&] { return logsOf({&legacy, &remote, &control}); };
  // The control's static peer reaches `here`, so `legacy` is found from there and answers.
  ASSERT_TRUE(ProcessLog::waitFor([&] { return control.discovered() >= 2; }, kFound)) << logs();
  ProcessLog::waitFor([] { return false; }, kAnnouncementWindow);
  EXPECT_EQ(remote.discovered(), 1) << "legacy sent no multicast, the remote only has control\n"
                                    << logs();
}

TEST_F(DiscoveryTest, DiscoveryServerConnectsClientsWhereMulticastIsUnavailable) {
  // `fastdds discovery` is a Python front end that runs fast-discovery-server as a child;
  // the server itself is started so that stopping it leaves nothing running.
  if (std::system("command -v fast-discovery-server >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "needs fast-discovery-server (Debian's fastdds-tools)";
  }
  NetworkNamespace ns("ds");  // loopback only: no route for multicast
  ProcessLog server_log("discovery_server");
  ChildProcess server(ns.shell("fast-discovery-server -i 0 -l 127.0.0.1 -p 11811 > '" +
                               server_log.path() + "' 2>&1"),
                      environmentOf({""}));
  Probe first(ns, "client1", {"", "", "127.0.0.1:11811"});
  Probe second(ns, "client2", {"", "", "127.0.0.1:11811"});
  Probe alone(ns, "no_server", {"SUBNET"});
  const auto logs = [&] {
    return logsOf({&first, &second, &alone}) + "--- server\n" + server_log.text();
  };
  // Each client: the server and the other client.
  ASSERT_TRUE(ProcessLog::waitFor(
      [&] { return first.discovered() == 2 && second.discovered() == 2; }, kFound))
      << logs();
  ASSERT_TRUE(ProcessLog::waitFor([&] { return alone.log.hasLine("READY"); }, kFound)) << logs();
  ProcessLog::waitFor([] { return false; }, kAnnouncementWindow);
  EXPECT_EQ(alone.discovered(), 0) << "multicast must be unavailable in this namespace\n" << logs();
  server.stop();
}

// ROS_SUPER_CLIENT: a Fast DDS discovery server introduces a plain client only to participants
// it shares a topic with, a super client to every participant the server knows (what `ros2`
// CLI tools need to see the whole graph). A bare Fast DDS client with a topic of its own and no
// ros_discovery_info is found by the super client and never by the plain one.
TEST_F(DiscoveryTest, SuperClientLearnsParticipantsAPlainClientDoesNot) {
  if (std::system("command -v fast-discovery-server >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "needs fast-discovery-server (Debian's fastdds-tools)";
  }
  NetworkNamespace ns("dss");  // loopback only: no route for multicast
  ProcessLog server_log("discovery_server_super");
  ChildProcess server(ns.shell("fast-discovery-server -i 0 -l 127.0.0.1 -p 11811 > '" +
                               server_log.path() + "' 2>&1"),
                      environmentOf({""}));
  const Discovery client{"", "", "127.0.0.1:11811"};
  Discovery super = client;
  super.super_client = "TRUE";
  Probe bare(ns, "bare_client", client, "--bare");
  Probe plain(ns, "plain_client", client);
  Probe super_client(ns, "super_client", super);
  const auto logs = [&] {
    return logsOf({&bare, &plain, &super_client}) + "--- server\n" + server_log.text();
  };
  ASSERT_TRUE(ProcessLog::waitFor([&] { return bare.log.hasLine("READY"); }, kFound)) << logs();
  // The super client: the server, the plain client and the bare one.
  ASSERT_TRUE(ProcessLog::waitFor([&] { return super_client.discovered() == 3; }, kFound))
      << logs();
  // The plain client: the server and the super client (both have ros_discovery_info), and,
  // one announcement period later, still not the bare participant.
  ASSERT_TRUE(ProcessLog::waitFor([&] { return plain.discovered() >= 2; }, kFound)) << logs();
  ProcessLog::waitFor([] { return false; }, kAnnouncementWindow);
  EXPECT_EQ(plain.discovered(), 2) << "a plain client must not learn the bare participant\n"
                                   << logs();
  server.stop();
}

}  // namespace
}  // namespace orchard_nav
