// Test probe for the discovery settings: one participant of our layer configured from this
// process's environment (ROS_AUTOMATIC_DISCOVERY_RANGE, ROS_STATIC_PEERS, ROS_LOCALHOST_ONLY,
// ROS_DISCOVERY_SERVER, ...) with one node, printing "READY" once it exists and
// "DISCOVERED <n>" each time the number of remote participants it has discovered changes
// (lines flushed at once, so a test waits on them). It has no topic of its own: a discovery
// server, which only introduces clients that share a topic (Fast DDS Discovery Server v2),
// connects two probes through ros_discovery_info, as it connects two Jazzy nodes. Ends on
// SIGTERM/SIGINT or after 60 s; exits 1 when the participant cannot be created (e.g. a static peer
// that does not resolve).
#include <chrono>
#include <cstdio>
#include <exception>
#include <vector>

#include "orchard_nav/ros/node.hpp"
#include "orchard_nav/ros/signal_watcher.hpp"

using namespace orchard_nav;

int main(int argc, char** argv) {
  ros::SignalWatcher signals;  // before any thread exists
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  try {
    ros::Context context;
    const ros::ShutdownBinding binding(signals, context.executor());
    ros::Node node(context,
                   ros::NodeOptions{"discovery_probe", "/", ros::parseRosArgs(argc, argv)});
    node.finishParameters();
    std::printf("READY\n");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    std::size_t reported = 0;
    while (context.executor().ok() && std::chrono::steady_clock::now() < deadline) {
      context.executor().spinUntil([] { return false; }, std::chrono::milliseconds(100));
      const std::size_t discovered = context.discoveredParticipants().size();
      if (discovered != reported) {
        reported = discovered;
        std::printf("DISCOVERED %zu\n", reported);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "discovery_probe: %s\n", e.what());
    return 1;
  }
  return 0;
}
