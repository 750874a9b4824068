// Our participant and a Cyclone DDS participant (a second vendor, as a Jazzy node on
// rmw_cyclonedds) find each other with multicast off on both sides: ours with
// ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST (no multicast locator, no multicast announcement) and
// ROS_STATIC_PEERS naming the Cyclone host, Cyclone with AllowMulticast=false and no peers. Each
// runs in its own network namespace, joined by a veth pair.
#include <gtest/gtest.h>

#include <chrono>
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

// Multicast off and no peer: Cyclone announces itself to nobody, so it learns of our
// participant only from the unicast announcements our ROS_STATIC_PEERS sends to its
// discovery port (participant index 0), and then answers.
const std::string kCycloneConfig =
    "<CycloneDDS><Domain id=\"any\"><General><AllowMulticast>false</AllowMulticast></General>"
    "<Discovery><ParticipantIndex>auto</ParticipantIndex></Discovery></Domain></CycloneDDS>";

TEST(CycloneDiscoveryTest, StaticPeersFindEachOtherWithMulticastOff) {
  if (!NetworkNamespace::available()) GTEST_SKIP() << "needs root and iproute2 (ip netns)";
  NetworkNamespace ours("cyo"), theirs("cyt");
  NetworkNamespace::link(ours, theirs, 216);
  const std::string domain = "ROS_DOMAIN_ID=" + std::to_string(test::processDomainId());
  ProcessLog probe_log("static_peer_probe"), cyclone_log("static_peer_cyclone");
  ChildProcess cyclone(theirs.shell("'" CYCLONE_DISCOVERY_PEER_PATH "' '" + kCycloneConfig +
                                    "' > '" + cyclone_log.path() + "' 2>&1"),
                       {domain});
  ChildProcess probe(
      ours.shell("'" DISCOVERY_PROBE_PATH "' > '" + probe_log.path() + "' 2>&1"),
      {domain, "ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST", "ROS_STATIC_PEERS=10.216.0.2",
       "ROS_LOCALHOST_ONLY=", "ROS_DISCOVERY_SERVER=", "ROS_SUPER_CLIENT="});
  const auto logs = [&] {
    return "--- ours\n" + probe_log.text() + "--- Cyclone\n" + cyclone_log.text();
  };
  const auto cyclone_sees_us = [&] {
    return cyclone_log.has([](const std::string& line) {
      return line.rfind("PARTICIPANT ", 0) == 0 && line.find("enclave=/;") != std::string::npos;
    });
  };
  EXPECT_TRUE(ProcessLog::waitFor(cyclone_sees_us, 30s)) << logs();
  EXPECT_TRUE(ProcessLog::waitFor([&] { return probe_log.hasLine("DISCOVERED 1"); }, 30s))
      << logs();
  probe.stop();
  EXPECT_EQ(cyclone.stop(), 0) << logs();
}

}  // namespace
}  // namespace orchard_nav
