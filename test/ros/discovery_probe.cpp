// Test probe for the discovery settings: one participant of our layer configured from this
// process's environment (ROS_AUTOMATIC_DISCOVERY_RANGE, ROS_STATIC_PEERS, ROS_LOCALHOST_ONLY,
// ROS_DISCOVERY_SERVER, ...) with one node, printing "READY" once it exists and
// "DISCOVERED <n>" each time the number of remote participants it has discovered changes
// (lines flushed at once, so a test waits on them). It has no topic of its own: a discovery
// server, which only introduces clients that share a topic (Fast DDS Discovery Server v2),
// connects two probes through ros_discovery_info, as it connects two Jazzy nodes. Ends on
// SIGTERM/SIGINT or after 60 s; exits 1 when the participant cannot be created (e.g. a static peer
// that does not resolve).
//
// With `--bare`: a plain Fast DDS participant instead (Fast DDS itself reads
// ROS_DISCOVERY_SERVER and becomes a client), with one writer on a topic nobody else uses and no
// ros_discovery_info: a discovery server introduces it only to super clients.
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "orchard_nav/ros/node.hpp"
#include "orchard_nav/ros/signal_watcher.hpp"

using namespace orchard_nav;

namespace {

namespace dds = eprosima::fastdds::dds;

int runBare(const ros::SignalWatcher& signals) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipant* participant =
      factory->create_participant(ros::resolveDomainId(-1), dds::PARTICIPANT_QOS_DEFAULT);
  if (participant == nullptr) {
    std::fprintf(stderr, "discovery_probe --bare: create_participant failed\n");
    return 1;
  }
  dds::TypeSupport type(new std_msgs::msg::StringPubSubType());
  dds::Publisher* publisher = nullptr;
  dds::Topic* topic = nullptr;
  dds::DataWriter* writer = nullptr;
  if (type.register_type(participant) == ReturnCode_t::RETCODE_OK) {
    publisher = participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    topic = participant->create_topic("rt/discovery_probe_bare", type.get_type_name(),
                                      dds::TOPIC_QOS_DEFAULT);
  }
  if (publisher != nullptr && topic != nullptr) {
    writer = publisher->create_datawriter(topic, dds::DATAWRITER_QOS_DEFAULT);
  }
  const bool ready = writer != nullptr;
  if (ready) {
    std::printf("READY\n");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (signals.received() == 0 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  } else {
    std::fprintf(stderr, "discovery_probe --bare: could not create its writer\n");
  }
  if (writer != nullptr) publisher->delete_datawriter(writer);
  if (topic != nullptr) participant->delete_topic(topic);
  if (publisher != nullptr) participant->delete_publisher(publisher);
  factory->delete_participant(participant);
  return ready ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  ros::SignalWatcher signals;  // before any thread exists
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  if (argc > 1 && std::string(argv[1]) == "--bare") return runBare(signals);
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
